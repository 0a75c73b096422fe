#pragma once

#include "core/calib/rig_calibration.h"
#include "gui/calibration/pair_calibration_state.h"

#include <optional>

#include <QString>
#include <QWizardPage>

class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace lookout::gui {

class LinePlot;

// Last page of the camera pair wizard: the two cameras in one rig (ComposeRig), K, φ, T,
// baseline and residuals, the expected range error at 0.5, 1 and 2 NM (ReportRig), Save (a
// rig file, SaveRig) and Apply (the main window processes the open recording with it).
class RigResultPage : public QWizardPage {
  Q_OBJECT

 public:
  RigResultPage(PairCalibrationState* state, QWidget* parent = nullptr);

  void initializePage() override;

  const std::optional<StereoRig>& rig() const { return rig_; }
  const std::optional<RigCalibrationReport>& report() const { return report_; }
  // Writes the rig file; false with the reason in message().
  bool SaveTo(const QString& path);
  QString saved_path() const { return saved_path_; }
  QString message() const;
  QTableWidget* error_table() const { return errors_; }

 signals:
  // Apply: the rig file (saved first) should be used for the open recording.
  void ApplyRequested(const QString& rig_path);

 private:
  void ChooseAndSave();

  PairCalibrationState* state_;
  std::optional<StereoRig> rig_;
  std::optional<RigCalibrationReport> report_;
  QString saved_path_;

  QLineEdit* name_ = nullptr;
  QLabel* cameras_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* errors_ = nullptr;
  LinePlot* plot_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* apply_ = nullptr;
  QLabel* message_ = nullptr;
};

}  // namespace lookout::gui
