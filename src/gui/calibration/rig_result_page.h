#pragma once

#include "core/calib/rig_calibration.h"
#include "gui/calibration/pair_calibration_state.h"

#include <memory>
#include <optional>

#include <QString>
#include <QWizardPage>

class QTableWidget;

namespace Ui {
class RigResultPage;
}

namespace lookout::gui {

// Last page of the camera pair wizard: the two cameras in one rig (ComposeRig), K, φ, T,
// baseline and residuals, the expected range error at 0.5, 1 and 2 NM (ReportRig), Save (a
// rig file, SaveRig) and Apply (the main window processes the open recording with it).
class RigResultPage : public QWizardPage {
  Q_OBJECT

 public:
  RigResultPage(PairCalibrationState* state, QWidget* parent = nullptr);
  ~RigResultPage() override;

  void initializePage() override;

  const std::optional<StereoRig>& rig() const { return rig_; }
  const std::optional<RigCalibrationReport>& report() const { return report_; }
  // Writes the rig file; false with the reason in message().
  bool SaveTo(const QString& path);
  QString saved_path() const { return saved_path_; }
  QString message() const;
  QTableWidget* error_table() const;

 signals:
  // Apply: the rig file (saved first) should be used for the open recording.
  void ApplyRequested(const QString& rig_path);

 private:
  void ChooseAndSave();

  PairCalibrationState* state_;
  std::optional<StereoRig> rig_;
  std::optional<RigCalibrationReport> report_;
  QString saved_path_;
  std::unique_ptr<Ui::RigResultPage> ui_;  // ui/calibration/rig_result_page.ui
};

}  // namespace lookout::gui
