#include "gui/plan_view.h"

#include "core/nav/angles.h"
#include "gui/display_format.h"
#include "gui/mouse_position.h"
#include "gui/plan_batch.h"
#include "gui/plan_symbols.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace lookout::gui {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Screen sizes in pixels: symbols stay this big at every range scale.
constexpr double kSymbolRadiusPx = 7.0;
constexpr double kPickRadiusPx = 14.0;
constexpr double kBearingMarginPx = 34.0;  // room outside the outer ring for the bearing ring
constexpr int kRingTextPx = 12;
constexpr int kBearingTextPx = 12;
constexpr double kNumberHeightPx = 11.0;
constexpr int kCaptionTextPx = 13;
// Course-up takes the course anew when it has turned this far from the one drawn up.
constexpr double kCourseUpResetDeg = 10.0;

Eigen::Vector2d AtBearing(double bearing_deg, double radius_m) {
  const double a = bearing_deg * kPi / 180.0;
  return radius_m * Eigen::Vector2d(std::sin(a), std::cos(a));
}

void SetColor(vtkTextActor* actor, const QColor& color) {
  actor->GetTextProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
}

void PlaceWorld(vtkTextActor* actor, const Eigen::Vector2d& at) {
  actor->GetPositionCoordinate()->SetValue(at.x(), at.y(), 0.5);
}

QString NmText(double nm) { return QString::number(nm, 'g', 3); }

// Polylines drawn in screen axes about `anchor` (x right, y up) turned onto the plan, where
// screen right and up are `right` and `up`.
std::vector<Polyline> Turned(std::vector<Polyline> lines, const Eigen::Vector2d& anchor,
                             const Eigen::Vector2d& right, const Eigen::Vector2d& up) {
  for (Polyline& line : lines) {
    for (Eigen::Vector2d& p : line) {
      const Eigen::Vector2d d = p - anchor;
      p = anchor + d.x() * right + d.y() * up;
    }
  }
  return lines;
}

}  // namespace

const std::vector<double>& PlanRangesNm() {
  static const std::vector<double> ranges = {0.25, 0.5, 1.0, 2.0, 3.0};
  return ranges;
}

double RingIntervalNm(double range_nm) {
  if (range_nm <= 0.25) return 0.05;
  if (range_nm <= 0.5) return 0.1;
  if (range_nm <= 1.0) return 0.25;
  return 0.5;
}

PlanView::PlanView(QWidget* parent)
    : QWidget(parent),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      frame_lines_(std::make_unique<PlanBatch>(PlanBatch::Kind::kLines, 0.0, 1.0f)),
      zone_(std::make_unique<PlanBatch>(PlanBatch::Kind::kLines, 0.05, 2.0f)),
      trails_(std::make_unique<PlanBatch>(PlanBatch::Kind::kDots, 0.1, 3.0f)),
      vectors_(std::make_unique<PlanBatch>(PlanBatch::Kind::kLines, 0.2, 1.6f)),
      symbols_(std::make_unique<PlanBatch>(PlanBatch::Kind::kLines, 0.3, 2.0f)),
      highlight_(std::make_unique<PlanBatch>(PlanBatch::Kind::kLines, 0.4, 2.0f)),
      colors_(ColorsFor(CurrentPalette())) {
  window_.AddRenderer(renderer_);
  // The picture covers every pixel: no background to erase first.
  setAttribute(Qt::WA_OpaquePaintEvent);
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0.0, 0.0, 100.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  for (PlanBatch* batch : Batches()) renderer_->AddActor(batch->actor());
  caption_ = AddText(kCaptionTextPx, false);
  caption_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption_->GetPositionCoordinate()->SetValue(0.01, 0.99);
  caption_->GetTextProperty()->SetVerticalJustificationToTop();
  setMinimumSize(240, 240);
}

PlanView::~PlanView() = default;

std::vector<PlanBatch*> PlanView::Batches() const {
  return {frame_lines_.get(), zone_.get(),    trails_.get(),
          vectors_.get(),     symbols_.get(), highlight_.get()};
}

vtkTextActor* PlanView::AddText(int size_px, bool world) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  vtkTextProperty* text = actor->GetTextProperty();
  text->SetFontSize(size_px);
  text->SetFontFamilyToArial();
  if (world) actor->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  renderer_->AddActor2D(actor);
  return actor;  // the renderer holds a reference
}

void PlanView::AddOrUpdateTarget(int id, const Target& target) {
  targets_[id] = target;
  targets_dirty_ = true;
}

void PlanView::RemoveTarget(int id) {
  if (targets_.erase(id) == 0) return;
  targets_dirty_ = true;
}

void PlanView::SetTargets(const std::vector<Target>& targets) {
  // Without own ship's velocity over ground a "true" vector is the relative one: say so.
  if (!targets.empty()) {
    const bool known = std::all_of(targets.begin(), targets.end(),
                                   [](const Target& t) { return t.true_motion_valid; });
    if (known != own_motion_known_) frame_dirty_ = true;
    own_motion_known_ = known;
  }
  std::set<int> present;
  for (const Target& t : targets) {
    present.insert(t.id);
    AddOrUpdateTarget(t.id, t);
  }
  std::vector<int> gone;
  for (const auto& [id, target] : targets_) {
    if (!present.count(id)) gone.push_back(id);
  }
  for (const int id : gone) RemoveTarget(id);
  targets_dirty_ = true;
}

void PlanView::SetAisContacts(const std::vector<AisContact>& contacts) {
  ais_.clear();
  for (const AisContact& c : contacts) {
    if (c.placed && c.fused_target == 0) ais_.push_back(c);
  }
  targets_dirty_ = true;
}

void PlanView::AddAisSymbols(double radius_m, double range_m) {
  ais_symbols_ = 0;
  for (const AisContact& c : ais_) {
    if (c.xz_m.norm() > range_m) continue;
    const QColor color = c.lost
                             ? colors_.target_lost
                             : alert_marks_.StationColorOf(c.mmsi, colors_).value_or(colors_.ais);
    // The heading when the station sends one, else its course over ground.
    const double heading_deg = std::isfinite(c.heading_true_deg) && std::isfinite(c.course_deg) &&
                                       std::isfinite(c.course_true_deg)
                                   ? c.course_deg + (c.heading_true_deg - c.course_true_deg)
                                   : c.course_deg;
    symbols_->Add(
        AisTriangle(c.xz_m, std::isfinite(heading_deg) ? heading_deg : 0.0, radius_m * 2.2), color);
    if (c.lost) {
      symbols_->Add(Cross(c.xz_m, radius_m * 1.3), color);
    } else {
      const Eigen::Vector2d v = true_vectors_ ? c.velocity_mps : c.velocity_rel_mps;
      const Eigen::Vector2d tip = c.xz_m + v * (vector_min_ * 60.0);
      if (v.allFinite() && (tip - c.xz_m).norm() > radius_m) {
        if (const auto inside = ClipToDisc(c.xz_m, tip, range_m)) vectors_->Add(*inside, color);
      }
    }
    ++ais_symbols_;
  }
}

void PlanView::SetSelectedTarget(int id) {
  if (id == selected_id_) return;
  selected_id_ = id;
  targets_dirty_ = true;
}

void PlanView::SetAlertMarks(const TargetAlertMarks& marks) {
  if (marks == alert_marks_) return;
  alert_marks_ = marks;
  targets_dirty_ = true;
}

void PlanView::SetGuardZone(const std::optional<PlanGuardZone>& zone) {
  if (zone == guard_zone_) return;
  guard_zone_ = zone;
  frame_dirty_ = true;
}

void PlanView::SetRangeNm(double range_nm) {
  const std::vector<double>& ranges = PlanRangesNm();
  const double snapped = *std::min_element(ranges.begin(), ranges.end(), [&](double a, double b) {
    return std::fabs(a - range_nm) < std::fabs(b - range_nm);
  });
  if (snapped == range_nm_) return;
  range_nm_ = snapped;
  frame_dirty_ = targets_dirty_ = true;
  emit RangeChanged(range_nm_);
}

void PlanView::SetVectorMinutes(int minutes) {
  vector_min_ = std::clamp(minutes, 1, 12);
  frame_dirty_ = targets_dirty_ = true;
}

void PlanView::SetTrueVectors(bool true_vectors) {
  true_vectors_ = true_vectors;
  frame_dirty_ = targets_dirty_ = true;
}

void PlanView::SetOrientation(PlanOrientation orientation) {
  if (orientation == orientation_) return;
  orientation_ = orientation;
  course_up_deg_.reset();  // taken anew from the course now
  SetOwnShip(heading_deg_, cog_deg_);
  frame_dirty_ = targets_dirty_ = true;
}

void PlanView::SetOwnShip(std::optional<double> heading_deg, std::optional<double> cog_deg) {
  heading_deg_ = heading_deg;
  cog_deg_ = cog_deg;
  if (orientation_ == PlanOrientation::kCourseUp && cog_deg_ &&
      (!course_up_deg_ || std::fabs(WrapDeg180(*cog_deg_ - *course_up_deg_)) > kCourseUpResetDeg))
    course_up_deg_ = *cog_deg_;
  // The scene turns with the heading: the bearing ring and the upright numbers follow it.
  if (std::fabs(WrapDeg180(up_bearing_deg() - drawn_up_deg_)) > 0.01 ||
      shown_orientation() != drawn_orientation_)
    frame_dirty_ = targets_dirty_ = true;
}

PlanOrientation PlanView::shown_orientation() const {
  if (!heading_deg_) return PlanOrientation::kHeadUp;
  if (orientation_ == PlanOrientation::kCourseUp && !course_up_deg_)
    return PlanOrientation::kHeadUp;
  return orientation_;
}

double PlanView::up_bearing_deg() const {
  switch (shown_orientation()) {
    case PlanOrientation::kHeadUp:
      return 0.0;
    case PlanOrientation::kNorthUp:
      return -*heading_deg_;
    case PlanOrientation::kCourseUp:
      return *course_up_deg_ - *heading_deg_;
  }
  return 0.0;
}

Eigen::Vector2d PlanView::ScreenOffset(double right_m, double up_m) const {
  const Eigen::Vector2d up = AtBearing(up_bearing_deg(), 1.0);
  const Eigen::Vector2d right(up.y(), -up.x());
  return right_m * right + up_m * up;
}

double PlanView::MetresPerPixel() const {
  const double half_min_px = std::max(60.0, std::min(width(), height()) / 2.0);
  return range_nm_ * kMetresPerNauticalMile / (half_min_px - kBearingMarginPx);
}

QSize PlanView::DeviceSize() const {
  const double ratio = devicePixelRatioF();
  return {static_cast<int>(std::lround(width() * ratio)),
          static_cast<int>(std::lround(height() * ratio))};
}

QPointF PlanView::PlanToWidget(const Eigen::Vector2d& plan_m) const {
  const double m_per_px = MetresPerPixel();
  const Eigen::Vector2d right = ScreenOffset(1.0, 0.0), up = ScreenOffset(0.0, 1.0);
  return {width() / 2.0 + plan_m.dot(right) / m_per_px, height() / 2.0 - plan_m.dot(up) / m_per_px};
}

int PlanView::TargetAt(const QPointF& pos) const {
  int best = 0;
  double best_px = kPickRadiusPx;
  for (const auto& [id, target] : targets_) {
    if (PlanPosition(target).norm() > range_nm_ * kMetresPerNauticalMile) continue;  // not shown
    const QPointF at = PlanToWidget(PlanPosition(target));
    const double d = std::hypot(at.x() - pos.x(), at.y() - pos.y());
    if (d <= best_px) {
      best_px = d;
      best = id;
    }
  }
  return best;
}

void PlanView::UpdateCamera() {
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetParallelScale(std::max(1, height()) / 2.0 * MetresPerPixel());
  const Eigen::Vector2d up = ScreenOffset(0.0, 1.0);
  camera->SetViewUp(up.x(), up.y(), 0.0);
}

void PlanView::RebuildFrame() {
  const double m_per_px = MetresPerPixel();
  const double range_m = range_nm_ * kMetresPerNauticalMile;
  const double ring_m = RingIntervalNm(range_nm_) * kMetresPerNauticalMile;
  for (const auto& label : frame_labels_) renderer_->RemoveActor2D(label);
  frame_labels_.clear();
  const auto add_label = [this](const QString& text, const Eigen::Vector2d& at, int size_px,
                                const QColor& color, bool centred) {
    vtkTextActor* label = AddText(size_px, true);
    label->SetInput(text.toUtf8().constData());
    if (centred) {
      label->GetTextProperty()->SetJustificationToCentered();
      label->GetTextProperty()->SetVerticalJustificationToCentered();
    }
    SetColor(label, color);
    PlaceWorld(label, at);
    frame_labels_.emplace_back(label);
  };

  frame_lines_->Clear();
  drawn_up_deg_ = up_bearing_deg();
  drawn_orientation_ = shown_orientation();
  // Range rings, numbered just right of the line straight up.
  const int rings = static_cast<int>(std::lround(range_m / ring_m));
  for (int i = 1; i <= rings; ++i) {
    const double r = ring_m * i;
    frame_lines_->Add(Circle({0.0, 0.0}, r, 96), colors_.range_ring);
    add_label(NmText(RingIntervalNm(range_nm_) * i),
              AtBearing(drawn_up_deg_ + 4.0, r) + ScreenOffset(3 * m_per_px, 3 * m_per_px),
              kRingTextPx, colors_.plan_text, false);
  }
  // Bearing ring: ticks every 5 degrees, longer every 10, numbers every 30; relative bearings
  // head-up, true bearings north- and course-up (true bearing b lies at relative b - heading).
  const double true_offset_deg =
      shown_orientation() == PlanOrientation::kHeadUp ? 0.0 : -*heading_deg_;
  const double bearing_r = range_m + 4.0 * m_per_px;
  frame_lines_->Add(Circle({0.0, 0.0}, bearing_r, 144), colors_.bearing_ring);
  for (int deg = 0; deg < 360; deg += 5) {
    const double at_deg = deg + true_offset_deg;
    const double tick_px = deg % 10 == 0 ? 8.0 : 4.0;
    frame_lines_->Add(
        {AtBearing(at_deg, bearing_r), AtBearing(at_deg, bearing_r + tick_px * m_per_px)},
        colors_.bearing_ring);
    if (deg % 30 == 0) {
      add_label(QStringLiteral("%1").arg(deg, 3, 10, QLatin1Char('0')),
                AtBearing(at_deg, bearing_r + 20.0 * m_per_px), kBearingTextPx, colors_.plan_text,
                true);
    }
  }
  // Own ship: a hull outline of fixed screen size and the heading line to the bearing ring.
  const double s = m_per_px;
  frame_lines_->Add({{-5 * s, -9 * s},
                     {-5 * s, 3 * s},
                     {0, 11 * s},
                     {5 * s, 3 * s},
                     {5 * s, -9 * s},
                     {-5 * s, -9 * s}},
                    colors_.own_ship);
  frame_lines_->Add({{0.0, 11 * s}, {0.0, bearing_r}}, colors_.own_ship);
  frame_lines_->Commit();
  zone_->Clear();
  if (guard_zone_) {
    zone_->Add(GuardZoneOutline(guard_zone_->min_range_m, guard_zone_->max_range_m,
                                guard_zone_->from_deg, guard_zone_->to_deg, range_m),
               colors_.guard_zone);
  }
  zone_->Commit();

  caption_->SetInput(
      tr("%1   %2 NM   rings %3 NM\nvectors %4 min %5")
          .arg(OrientationCaption(), NmText(range_nm_), NmText(RingIntervalNm(range_nm_)))
          .arg(vector_min_)
          .arg(!true_vectors_      ? tr("relative")
               : own_motion_known_ ? tr("true")
                                   : tr("relative (own motion unknown)"))
          .toUtf8()
          .constData());
  SetColor(caption_, colors_.plan_text);
  renderer_->SetBackground(colors_.plan_background.redF(), colors_.plan_background.greenF(),
                           colors_.plan_background.blueF());
  frame_dirty_ = false;
}

QString PlanView::OrientationCaption() const {
  const PlanOrientation shown = shown_orientation();
  if (shown != orientation_) {
    return orientation_ == PlanOrientation::kNorthUp ? tr("HEAD UP (north-up: no heading)")
                                                     : tr("HEAD UP (course-up: no heading)");
  }
  switch (shown) {
    case PlanOrientation::kHeadUp:
      return tr("HEAD UP");
    case PlanOrientation::kNorthUp:
      return tr("NORTH UP");
    case PlanOrientation::kCourseUp:
      return tr("COURSE UP %1").arg(std::lround(*course_up_deg_) % 360, 3, 10, QLatin1Char('0'));
  }
  return {};
}

void PlanView::RebuildTargets() {
  const double m_per_px = MetresPerPixel();
  const double radius_m = kSymbolRadiusPx * m_per_px;
  // Nothing is drawn past the outer ring, as on a radar: the table lists the farther targets.
  const double range_m = range_nm_ * kMetresPerNauticalMile;
  const auto add_clipped = [range_m](PlanBatch* batch, const Eigen::Vector2d& a,
                                     const Eigen::Vector2d& b, const QColor& color) {
    if (const auto inside = ClipToDisc(a, b, range_m)) batch->Add(*inside, color);
  };
  trails_->Clear();
  vectors_->Clear();
  symbols_->Clear();
  highlight_->Clear();
  for (const auto& [id, target] : targets_) {
    const Eigen::Vector2d at = PlanPosition(target);
    if (at.norm() > range_m) continue;
    const std::optional<QColor> alert = alert_marks_.ColorOf(id, colors_);
    const QColor color = alert                                    ? *alert
                         : target.state == TrackState::kAcquiring ? colors_.target_acquiring
                         : target.state == TrackState::kLost      ? colors_.target_lost
                                                                  : colors_.target;
    // An alerted target's symbol is doubled while lit: it reads at a glance.
    if (alert) symbols_->Add(Circle(at, radius_m * 1.35, 28), *alert);
    for (const TrailPoint& past : target.trail) {
      if (past.xz_m.norm() <= range_m) trails_->AddDot(past.xz_m, colors_.trail);
    }
    switch (target.state) {
      case TrackState::kAcquiring:
        symbols_->Add(BrokenCircle(at, radius_m), color);
        break;
      case TrackState::kTracking:
        symbols_->Add(Circle(at, radius_m, 24), color);
        break;
      case TrackState::kLost:
        symbols_->Add(Circle(at, radius_m, 24), color);
        symbols_->Add(Cross(at, radius_m * 1.3), color);
        break;
    }
    // A lost target has no vector: its motion is no longer measured; nor has one whose
    // vector is not yet valid: better none than a confident wrong one. A valid one carries the
    // cone of its course's ±2 s.d.
    if (target.state != TrackState::kLost && target.vector_valid) {
      if (const auto tip = VectorTip(target, vector_min_ * 60.0, true_vectors_)) {
        const Eigen::Vector2d dir = *tip - at;
        if (dir.norm() > radius_m) {
          const Eigen::Vector2d from = at + dir.normalized() * radius_m;
          add_clipped(vectors_.get(), from, *tip, color);
          const double spread_deg = std::min(30.0, 2.0 * target.course_sd_deg);
          if (std::isfinite(spread_deg) && spread_deg > 0.5) {
            for (const Polyline& side : VectorCone(from, *tip, spread_deg))
              add_clipped(trails_.get(), side.front(), side.back(), colors_.trail);
          }
        }
      }
    }
    const double outer_m = alert ? radius_m * 1.35 : radius_m;  // clear of the doubled ring
    // The number beside the symbol, upright on the screen however the plan is turned.
    const Eigen::Vector2d number_at = at + ScreenOffset(outer_m + 3 * m_per_px, radius_m * 0.4);
    symbols_->Add(Turned(StrokeNumber(id, number_at, kNumberHeightPx * m_per_px), number_at,
                         ScreenOffset(1.0, 0.0), ScreenOffset(0.0, 1.0)),
                  id == selected_id_ ? colors_.selected : color);

    const bool selected = id == selected_id_;
    const bool cpa_alarm = alert_marks_.cpa.count(id) > 0;
    if (selected) highlight_->Add(SquareCorners(at, radius_m * 1.8), colors_.selected);
    if (!selected && !cpa_alarm) continue;
    if (const auto cpa = CpaPoint(target)) {
      // Relative track to the CPA point, dashed; the CPA point; and own ship to it. A CPA/TCPA
      // alarm's is drawn in the alarm's colour whether the target is selected or not.
      const QColor& line = cpa_alarm ? colors_.alert_alarm : colors_.cpa;
      for (const Polyline& dash : Dashes(at, *cpa, 6 * m_per_px, 4 * m_per_px)) {
        add_clipped(highlight_.get(), dash.front(), dash.back(), line);
      }
      if (cpa->norm() <= range_m) {
        highlight_->Add(Circle(*cpa, 3.5 * m_per_px, 12), line);
        if (cpa_alarm) highlight_->Add(Cross(*cpa, 2.5 * m_per_px), line);
      }
      add_clipped(highlight_.get(), {0.0, 0.0}, *cpa, line);
    }
  }
  AddAisSymbols(radius_m, range_m);
  trails_->Commit();
  vectors_->Commit();
  symbols_->Commit();
  highlight_->Commit();
  targets_dirty_ = false;
}

void PlanView::Render() {
  // Hidden (its dock closed): a render would be thrown away; the next paint draws what changed.
  if (!isVisible()) return;
  RenderImage();
  update();
}

bool PlanView::NeedsRender() const {
  return frame_dirty_ || targets_dirty_ || image_.size() != DeviceSize();
}

void PlanView::RenderImage() {
  if (!window_.available()) return;
  const auto start = std::chrono::steady_clock::now();
  const double ratio = devicePixelRatioF();
  if (ratio != batch_pixel_ratio_) {
    for (PlanBatch* batch : Batches()) batch->SetDevicePixelRatio(ratio);
    batch_pixel_ratio_ = ratio;
  }
  UpdateCamera();
  if (frame_dirty_) RebuildFrame();
  if (targets_dirty_) RebuildTargets();
  image_ = window_.Render(DeviceSize(), ratio);
  last_render_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void PlanView::paintEvent(QPaintEvent* /*event*/) {
  QPainter painter(this);
  if (!window_.available()) {
    PaintUnavailable(&painter);
    return;
  }
  // Normally Render() has drawn the picture already; a resize, a palette change or a first
  // show leaves it stale, and it is drawn here, once.
  if (NeedsRender()) RenderImage();
  painter.drawImage(QPointF(0.0, 0.0), image_);
}

void PlanView::PaintUnavailable(QPainter* painter) {
  painter->fillRect(rect(), colors_.plan_background);
  painter->setPen(colors_.plan_text);
  painter->drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                    tr("Plan view unavailable: %1").arg(window_.error()));
}

void PlanView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) emit TargetClicked(TargetAt(MousePosition(event)));
  event->accept();
}

void PlanView::wheelEvent(QWheelEvent* event) {
  const std::vector<double>& ranges = PlanRangesNm();
  const auto it = std::find(ranges.begin(), ranges.end(), range_nm_);
  const long index = it - ranges.begin();
  const int steps = event->angleDelta().y() / 120;
  // Wheel away from the officer zooms in (smaller range), as on a map.
  const long next = std::clamp<long>(index - steps, 0, static_cast<long>(ranges.size()) - 1);
  if (steps != 0 && next != index) {
    SetRangeNm(ranges[static_cast<size_t>(next)]);
    Render();
  }
  event->accept();
}

// Both leave the picture stale; the repaint Qt sends (or update()) draws it anew.
void PlanView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  frame_dirty_ = targets_dirty_ = true;  // symbols and labels are sized in pixels
}

void PlanView::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() != QEvent::PaletteChange) return;
  colors_ = ColorsFor(CurrentPalette());
  frame_dirty_ = targets_dirty_ = true;
  update();
}

}  // namespace lookout::gui
