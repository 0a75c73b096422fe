#pragma once

#include "gui/calibration/pair_calibration_state.h"

#include <array>
#include <memory>

#include <QWizardPage>

class QLineEdit;
class QPushButton;

namespace Ui {
class SourcePage;
}

namespace lookout::gui {

// First page of the camera pair wizard: where the images come from (image folders per camera
// or a recording; live cameras through a recording of them, File ▸ Connect cameras…) and the
// calibration board. Leaving it writes PairCalibrationState::inputs.
class SourcePage : public QWizardPage {
  Q_OBJECT

 public:
  SourcePage(PairCalibrationState* state, QWidget* parent = nullptr);
  ~SourcePage() override;

  // What the browse buttons fill in (tests call them directly).
  void SetImageFolders(const QString& left, const QString& right);
  void SetLandmarkImages(const QString& left, const QString& right);
  void SetRecording(const QString& dir, int landmark_frame = 0);
  void SetBoard(const BoardSpec& board);
  void SetUseBoard(bool use);

  bool isComplete() const override;
  bool validatePage() override;
  // The inputs as the page shows them.
  PairCalibrationInputs Collect() const;

 signals:
  // "Connect cameras…" was pressed (the main window opens its connect dialog).
  void ConnectCamerasRequested();

 private:
  // A path field of the form and its Browse… button, which asks for a folder or an image.
  void ConnectBrowse(QLineEdit* edit, QPushButton* browse, bool folder, const QString& title);
  void UpdateEnabled();

  PairCalibrationState* state_;
  std::unique_ptr<Ui::SourcePage> ui_;  // ui/calibration/source_page.ui
  std::array<QLineEdit*, 2> board_folder_{};
  std::array<QLineEdit*, 2> landmark_image_{};
  QList<QWidget*> folder_widgets_, recording_widgets_, board_widgets_;
};

}  // namespace lookout::gui
