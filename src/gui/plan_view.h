#pragma once

#include "core/fusion/ais_contact.h"
#include "core/track/target.h"
#include "gui/alert_marks.h"
#include "gui/display_colors.h"
#include "gui/offscreen_vtk_window.h"

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QPointF>
#include <QWidget>
#include <vtkSmartPointer.h>

class QPainter;
class vtkRenderer;
class vtkTextActor;

namespace lookout::gui {

class PlanBatch;

// The guard zone of the target alerts (AlertOptions::targets): a range band and a sector,
// clockwise from ahead from `from_deg` to `to_deg` (equal: all round).
struct PlanGuardZone {
  double min_range_m = 0.0;
  double max_range_m = 0.0;
  double from_deg = 0.0;
  double to_deg = 0.0;
  bool operator==(const PlanGuardZone& o) const {
    return min_range_m == o.min_range_m && max_range_m == o.max_range_m && from_deg == o.from_deg &&
           to_deg == o.to_deg;
  }
};

// Which way the plan is drawn (IEC 62388 §5.23): head-up (own heading up, relative
// bearings), north-up (true north up, own ship turning on it) or course-up (own course over
// ground up, re-referenced when the course has changed by 10 deg, as a radar's course-up
// reset). North- and course-up need a valid heading: without one the plan is drawn head-up and
// says so.
enum class PlanOrientation { kHeadUp, kNorthUp, kCourseUp };

// Range scales offered (NM, the radius of the outermost ring) and their ring spacing.
const std::vector<double>& PlanRangesNm();
double RingIntervalNm(double range_nm);

// The plan (radar-like) view in VTK: own ship at the centre, head-, north- or course-up (the
// whole scene turned by the VTK camera, labels kept upright); range rings, a bearing
// ring, ARPA symbols for the targets (IEC 62288 / 62388: circle while tracked, broken circle
// while acquiring, crossed when lost, square corners when selected), past-position dots,
// course/speed vectors (true or relative), CPA point and line of the selected target. Alerts
// (issue 19): an alerted target's symbol doubled in its alert's colour, flashing until the
// alert is acknowledged; the CPA point and line of every target with a CPA/TCPA alarm; the
// guard zone when it is on.
// Symbols keep their size on screen at every scale. Id-keyed like RTAB-Map's CloudViewer:
// AddOrUpdateTarget(id, ...), RemoveTarget(id). Changes are drawn by the next Render().
//
// A plain QWidget: VTK draws the scene offscreen and the widget paints the picture. As a
// QVTKOpenGLNativeWidget (a QOpenGLWidget) it made Qt 5.15 compose the whole main window
// through OpenGL on every repaint; on software OpenGL (Mesa llvmpipe: Xvfb, CI, bridge PCs
// without a GPU driver) that cost 15-40 ms a repaint and made the GUI event loop late by up to
// 46 ms (p99 25 ms) playing 1080p, against 13 ms (p99 8 ms) with the plan hidden
// (bench/display_bench.cc). Without OpenGL it shows a line saying it is unavailable.
class PlanView : public QWidget {
  Q_OBJECT

 public:
  explicit PlanView(QWidget* parent = nullptr);
  ~PlanView() override;

  void AddOrUpdateTarget(int id, const Target& target);
  void RemoveTarget(int id);
  // AddOrUpdateTarget() for each of `targets`, RemoveTarget() for every other number.
  void SetTargets(const std::vector<Target>& targets);
  void SetSelectedTarget(int id);
  int selected_target() const { return selected_id_; }
  void SetAlertMarks(const TargetAlertMarks& marks);
  const TargetAlertMarks& alert_marks() const { return alert_marks_; }
  // nullopt: no guard zone drawn (the guard zone alert is off).
  void SetGuardZone(const std::optional<PlanGuardZone>& zone);
  const std::optional<PlanGuardZone>& guard_zone() const { return guard_zone_; }
  size_t target_count() const { return targets_.size(); }
  // AIS stations (issue 18): those placed and not fused with a target are drawn with the
  // IEC 62288 AIS symbol (a triangle pointing along the heading, its heading line, the
  // COG/SOG vector); a lost one crossed out.
  void SetAisContacts(const std::vector<AisContact>& contacts);
  size_t ais_symbol_count() const { return ais_symbols_; }

  void SetRangeNm(double range_nm);  // snapped to the nearest of PlanRangesNm()
  double range_nm() const { return range_nm_; }
  void SetVectorMinutes(int minutes);  // 1..12
  int vector_minutes() const { return vector_min_; }
  void SetTrueVectors(bool true_vectors);
  bool true_vectors() const { return true_vectors_; }
  void SetOrientation(PlanOrientation orientation);
  PlanOrientation orientation() const { return orientation_; }
  // Own ship's true heading and course over ground, each empty while unknown or stale.
  void SetOwnShip(std::optional<double> heading_deg, std::optional<double> cog_deg);
  // What is drawn: the orientation chosen, or head-up while its reference is unknown.
  PlanOrientation shown_orientation() const;
  // The relative bearing (clockwise from ahead) drawn straight up.
  double up_bearing_deg() const;

  // Rebuilds what changed, renders at once and schedules a repaint; call it before grabbing
  // the widget. Does nothing while hidden: the scene is drawn when the widget shows again.
  void Render();
  double last_render_ms() const { return last_render_ms_; }

  // The target whose symbol is within reach of widget position `pos`, or 0.
  int TargetAt(const QPointF& pos) const;
  // Widget position of plan coordinates (x starboard, y ahead, metres).
  QPointF PlanToWidget(const Eigen::Vector2d& plan_m) const;

 signals:
  void TargetClicked(int id);  // 0: clicked where there is none
  void RangeChanged(double range_nm);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  double MetresPerPixel() const;
  // A screen-aligned offset (right, up; metres) as a plan vector: labels and numbers upright.
  Eigen::Vector2d ScreenOffset(double right_m, double up_m) const;
  QSize DeviceSize() const;  // the widget in device pixels
  bool NeedsRender() const;  // the picture is stale: scene, colours or size changed
  void RenderImage();        // Render() without the repaint
  void PaintUnavailable(QPainter* painter);
  void UpdateCamera();
  void RebuildFrame();  // rings, bearing ring, own ship, captions, guard zone
  std::vector<PlanBatch*> Batches() const;
  QString OrientationCaption() const;
  void RebuildTargets();  // symbols, vectors, trails, labels, CPA
  void AddAisSymbols(double radius_m, double range_m);
  vtkTextActor* AddText(int size_px, bool world);

  OffscreenVtkWindow window_;  // first: destroyed last, after what it draws
  vtkSmartPointer<vtkRenderer> renderer_;
  std::unique_ptr<PlanBatch> frame_lines_;
  std::unique_ptr<PlanBatch> zone_;  // the guard zone
  std::unique_ptr<PlanBatch> trails_;
  std::unique_ptr<PlanBatch> vectors_;
  std::unique_ptr<PlanBatch> symbols_;
  std::unique_ptr<PlanBatch> highlight_;
  std::vector<vtkSmartPointer<vtkTextActor>> frame_labels_;  // ring and bearing numbers
  vtkSmartPointer<vtkTextActor> caption_;

  std::map<int, Target> targets_;
  std::vector<AisContact> ais_;   // placed, unfused
  bool own_motion_known_ = true;  // the targets' true motion is over ground (own SOG known)
  size_t ais_symbols_ = 0;        // drawn at the last rebuild
  int selected_id_ = 0;
  TargetAlertMarks alert_marks_;
  std::optional<PlanGuardZone> guard_zone_;
  double range_nm_ = 2.0;  // the rig sees ships to about 2 NM
  int vector_min_ = 6;
  bool true_vectors_ = true;
  PlanOrientation orientation_ = PlanOrientation::kHeadUp;
  std::optional<double> heading_deg_;
  std::optional<double> cog_deg_;
  std::optional<double> course_up_deg_;  // the true course drawn up in course-up
  double drawn_up_deg_ = 0.0;            // up_bearing_deg() of the last frame rebuild
  PlanOrientation drawn_orientation_ = PlanOrientation::kHeadUp;  // and its shown_orientation()
  DisplayColors colors_;
  bool frame_dirty_ = true;
  bool targets_dirty_ = true;
  QImage image_;  // the last render, in device pixels
  double batch_pixel_ratio_ = 1.0;
  double last_render_ms_ = 0.0;
};

}  // namespace lookout::gui
