#pragma once

#include "gui/calibration/pair_calibration_state.h"

#include <array>

#include <QWizardPage>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QSpinBox;

namespace lookout::gui {

// First page of the camera pair wizard: where the images come from (image folders per camera
// or a recording; live cameras through a recording of them, File ▸ Connect cameras…) and the
// calibration board. Leaving it writes PairCalibrationState::inputs.
class SourcePage : public QWizardPage {
  Q_OBJECT

 public:
  SourcePage(PairCalibrationState* state, QWidget* parent = nullptr);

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
  QWidget* MakeFolderRow(QLineEdit** edit, bool folder, const QString& title);
  void UpdateEnabled();

  PairCalibrationState* state_;
  QRadioButton* folders_radio_ = nullptr;
  QRadioButton* recording_radio_ = nullptr;
  std::array<QLineEdit*, 2> board_folder_{};
  std::array<QLineEdit*, 2> landmark_image_{};
  QLineEdit* recording_ = nullptr;
  QSpinBox* first_frame_ = nullptr;
  QSpinBox* frame_step_ = nullptr;
  QSpinBox* max_views_ = nullptr;
  QSpinBox* landmark_frame_ = nullptr;
  QCheckBox* use_board_ = nullptr;
  QComboBox* board_kind_ = nullptr;
  QSpinBox* board_cols_ = nullptr;
  QSpinBox* board_rows_ = nullptr;
  QDoubleSpinBox* square_mm_ = nullptr;
  QLabel* message_ = nullptr;
  QList<QWidget*> folder_widgets_, recording_widgets_, board_widgets_;
};

}  // namespace lookout::gui
