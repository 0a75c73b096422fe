#pragma once

#include "gui/calibration/pair_calibration_state.h"

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QWizardPage>
#include <opencv2/core.hpp>

class QTableWidget;

namespace Ui {
class PointsPage;
}

namespace lookout::gui {

class ClickImageView;

// One camera's pose (and, without a board, its intrinsics) from surveyed points (ch. 2.5):
// the survey is loaded or typed into the table, each point clicked in the camera's image
// (magnifier, then RefineCorner to the sub-pixel corner), and once there are enough the camera
// is calibrated again at every click: CalibratePoseFromPoints with the board's K, else
// CalibrateCameraFromPoints. Each point shows its residual, outliers in the warning colour,
// and the points not yet clicked where the calibration so far predicts them.
class PointsPage : public QWizardPage {
  Q_OBJECT

 public:
  // Points needed before calibrating: PnP with a known K, the DLT without one.
  static constexpr int kMinPointsWithK = 4;
  static constexpr int kMinPointsWithoutK = 6;
  static constexpr int kColumnResidual = 6;

  PointsPage(PairCalibrationState* state, Side side, QWidget* parent = nullptr);
  ~PointsPage() override;

  void initializePage() override;
  bool isComplete() const override;

  // Files (name,x_m,y_m,z_m; or x_m,y_m,z_m,u_px,v_px with the pixels already measured).
  // False with the reason in message() when the file does not load.
  bool LoadSurvey(const QString& path);
  bool LoadPoints(const QString& path);
  // Selects the point to be clicked next; false for an unknown name.
  bool SelectPoint(const QString& name);
  // A click at an image pixel, as the mouse would give it.
  void ClickPixel(const QPointF& image_px);
  // Where the page's points stand: the clicked ones with their (refined) pixels.
  std::vector<SurveyedPoint> PlacedPoints() const;
  const std::optional<CameraCalibration>& calibration() const {
    return state_->camera(side_).calibration;
  }
  QString message() const;
  QTableWidget* table() const;
  ClickImageView* image_view() const;

 private:
  struct Row {
    SurveyedPoint point;  // position; pixel valid when placed
    bool placed = false;
    bool refined = false;  // RefineCorner moved it onto a corner
    std::optional<PointResidual> residual;
  };

  void SetRows(std::vector<Row> rows);
  void FillTable();
  void OnCellEdited(int row, int column);
  void Recalibrate();
  void UpdateMarks();
  void SelectNextUnplaced(int after);
  void SetMessage(const QString& text, bool error);
  void AddRow();
  void RemoveSelectedRow();
  void ClearSelectedPixel();

  PairCalibrationState* state_;
  const Side side_;
  int generation_ = -1;
  cv::Mat image_bgr_;
  std::vector<Row> rows_;
  bool filling_ = false;   // the table is being filled: its edits are not the user's
  QString click_warning_;  // about the last click (no corner found there)

  std::unique_ptr<Ui::PointsPage> ui_;  // ui/calibration/points_page.ui
};

}  // namespace lookout::gui
