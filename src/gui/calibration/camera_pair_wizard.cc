#include "gui/calibration/camera_pair_wizard.h"

#include "gui/calibration/intrinsics_page.h"
#include "gui/calibration/points_page.h"
#include "gui/calibration/rig_result_page.h"
#include "gui/calibration/source_page.h"

namespace lookout::gui {

CameraPairWizard::CameraPairWizard(const QString& recording_dir, QWidget* parent)
    : QWizard(parent) {
  setWindowTitle(tr("Calibrate camera pair"));
  // The classic style draws from the application palette, so day, dusk and night apply.
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnStartPage, true);
  source_ = new SourcePage(&state_, this);
  connect(source_, &SourcePage::ConnectCamerasRequested, this,
          &CameraPairWizard::ConnectCamerasRequested);
  if (!recording_dir.isEmpty()) source_->SetRecording(recording_dir);
  setPage(kSource, source_);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    intrinsics_[s] = new IntrinsicsPage(&state_, side, this);
    points_[s] = new PointsPage(&state_, side, this);
  }
  setPage(kIntrinsicsLeft, intrinsics_[0]);
  setPage(kIntrinsicsRight, intrinsics_[1]);
  setPage(kPointsLeft, points_[0]);
  setPage(kPointsRight, points_[1]);
  result_ = new RigResultPage(&state_, this);
  setPage(kResult, result_);
  setStartId(kSource);
  connect(result_, &RigResultPage::ApplyRequested, this, &CameraPairWizard::RigApplied);
  resize(1400, 900);
}

int CameraPairWizard::nextId() const {
  switch (currentId()) {
    case kSource:
      return state_.inputs.use_board ? kIntrinsicsLeft : kPointsLeft;
    case kIntrinsicsLeft:
      return kIntrinsicsRight;
    case kIntrinsicsRight:
      return kPointsLeft;
    case kPointsLeft:
      return kPointsRight;
    case kPointsRight:
      return kResult;
    default:
      return -1;
  }
}

}  // namespace lookout::gui
