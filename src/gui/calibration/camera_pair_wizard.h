#pragma once

#include "gui/calibration/pair_calibration_state.h"

#include <QWizard>

namespace lookout::gui {

class IntrinsicsPage;
class PointsPage;
class RigResultPage;
class SourcePage;

// Tools ▸ Calibrate camera pair…: images → each camera's intrinsics from a board → each
// camera's pose from surveyed points → the rig, saved and applied. The pages collect clicks and
// frames and show results; the mathematics is core/calib's (GUIDE §4). Without a board the
// intrinsics pages are skipped and each camera is calibrated from its points alone.
class CameraPairWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kSource, kIntrinsicsLeft, kIntrinsicsRight, kPointsLeft, kPointsRight, kResult };

  // `recording_dir`: the recording open in the main window, offered as the source.
  explicit CameraPairWizard(const QString& recording_dir = {}, QWidget* parent = nullptr);

  int nextId() const override;

  SourcePage* source_page() const { return source_; }
  IntrinsicsPage* intrinsics_page(Side side) const { return intrinsics_[static_cast<int>(side)]; }
  PointsPage* points_page(Side side) const { return points_[static_cast<int>(side)]; }
  RigResultPage* result_page() const { return result_; }
  const PairCalibrationState& state() const { return state_; }

 signals:
  // The user applied the rig saved at `rig_path` (MainWindow::ApplyRig).
  void RigApplied(const QString& rig_path);
  // The source page's "Connect cameras…" (to record the cameras for calibrating them).
  void ConnectCamerasRequested();

 private:
  PairCalibrationState state_;
  SourcePage* source_ = nullptr;
  std::array<IntrinsicsPage*, 2> intrinsics_{};
  std::array<PointsPage*, 2> points_{};
  RigResultPage* result_ = nullptr;
};

}  // namespace lookout::gui
