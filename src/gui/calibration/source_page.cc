#include "gui/calibration/source_page.h"

#include "gui/calibration/calibration_inputs.h"

#include "ui_source_page.h"
#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>

namespace lookout::gui {

SourcePage::SourcePage(PairCalibrationState* state, QWidget* parent)
    : QWizardPage(parent), state_(state), ui_(std::make_unique<Ui::SourcePage>()) {
  ui_->setupUi(this);
  board_folder_ = {ui_->left_board_folder, ui_->right_board_folder};
  landmark_image_ = {ui_->left_landmark_image, ui_->right_landmark_image};
  // Live cameras: the board and the points are taken from a recording of them, made first.
  connect(ui_->connect_cameras, &QPushButton::clicked, this, &SourcePage::ConnectCamerasRequested);
  ConnectBrowse(ui_->left_board_folder, ui_->left_board_browse, true,
                tr("Board images, %1 camera").arg(tr("left")));
  ConnectBrowse(ui_->left_landmark_image, ui_->left_landmark_browse, false,
                tr("Surveyed points image, %1 camera").arg(tr("left")));
  ConnectBrowse(ui_->right_board_folder, ui_->right_board_browse, true,
                tr("Board images, %1 camera").arg(tr("right")));
  ConnectBrowse(ui_->right_landmark_image, ui_->right_landmark_browse, false,
                tr("Surveyed points image, %1 camera").arg(tr("right")));
  ConnectBrowse(ui_->recording, ui_->recording_browse, true, tr("Recording folder"));
  folder_widgets_ << ui_->left_board_row << ui_->left_landmark_row << ui_->right_board_row
                  << ui_->right_landmark_row;
  recording_widgets_ << ui_->recording_row << ui_->frames << ui_->landmark_row;
  board_widgets_ << ui_->board_kind << ui_->board_cols << ui_->board_rows << ui_->square_mm;
  const BoardSpec board;
  ui_->board_cols->setValue(board.cols);
  ui_->board_rows->setValue(board.rows);
  ui_->square_mm->setValue(board.square_m * 1000.0);

  for (QRadioButton* radio : {ui_->folders_radio, ui_->recording_radio}) {
    connect(radio, &QRadioButton::toggled, this, [this] { UpdateEnabled(); });
  }
  connect(ui_->use_board, &QCheckBox::toggled, this, [this] { UpdateEnabled(); });
  UpdateEnabled();
}

SourcePage::~SourcePage() = default;

void SourcePage::ConnectBrowse(QLineEdit* line, QPushButton* browse, bool folder,
                               const QString& title) {
  connect(line, &QLineEdit::textChanged, this, &SourcePage::completeChanged);
  connect(browse, &QPushButton::clicked, this, [this, line, folder, title] {
    const QString start = line->text().isEmpty() ? QDir::homePath() : line->text();
    const QString path =
        folder ? QFileDialog::getExistingDirectory(this, title, start)
               : QFileDialog::getOpenFileName(this, title, start,
                                              tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)"));
    if (!path.isEmpty()) line->setText(path);
  });
}

void SourcePage::UpdateEnabled() {
  const bool folders = ui_->folders_radio->isChecked();
  for (QWidget* w : folder_widgets_) w->setEnabled(folders);
  for (QWidget* w : recording_widgets_) w->setEnabled(!folders);
  for (QWidget* w : board_widgets_) w->setEnabled(ui_->use_board->isChecked());
  // Board image folders mean nothing without a board.
  for (QLineEdit* edit : board_folder_)
    edit->parentWidget()->setEnabled(folders && ui_->use_board->isChecked());
  emit completeChanged();
}

void SourcePage::SetImageFolders(const QString& left, const QString& right) {
  ui_->folders_radio->setChecked(true);
  board_folder_[0]->setText(left);
  board_folder_[1]->setText(right);
}

void SourcePage::SetLandmarkImages(const QString& left, const QString& right) {
  ui_->folders_radio->setChecked(true);
  landmark_image_[0]->setText(left);
  landmark_image_[1]->setText(right);
}

void SourcePage::SetRecording(const QString& dir, int landmark_frame) {
  ui_->recording_radio->setChecked(true);
  ui_->recording->setText(dir);
  ui_->landmark_frame->setValue(landmark_frame);
}

void SourcePage::SetBoard(const BoardSpec& board) {
  ui_->board_kind->setCurrentIndex(board.kind == BoardSpec::Kind::kCharuco ? 1 : 0);
  ui_->board_cols->setValue(board.cols);
  ui_->board_rows->setValue(board.rows);
  ui_->square_mm->setValue(board.square_m * 1000.0);
}

void SourcePage::SetUseBoard(bool use) { ui_->use_board->setChecked(use); }

PairCalibrationInputs SourcePage::Collect() const {
  PairCalibrationInputs in;
  in.kind = ui_->folders_radio->isChecked() ? PairCalibrationInputs::Kind::kImageFolders
                                            : PairCalibrationInputs::Kind::kRecording;
  for (int side = 0; side < 2; ++side) {
    in.board_folders[side] = board_folder_[side]->text().trimmed();
    in.landmark_images[side] = landmark_image_[side]->text().trimmed();
  }
  in.recording_dir = ui_->recording->text().trimmed();
  in.first_frame = ui_->first_frame->value();
  in.frame_step = ui_->frame_step->value();
  in.max_views = ui_->max_views->value();
  in.landmark_frame = ui_->landmark_frame->value();
  in.use_board = ui_->use_board->isChecked();
  in.board.kind = ui_->board_kind->currentIndex() == 1 ? BoardSpec::Kind::kCharuco
                                                       : BoardSpec::Kind::kChessboard;
  in.board.cols = ui_->board_cols->value();
  in.board.rows = ui_->board_rows->value();
  in.board.square_m = ui_->square_mm->value() / 1000.0;
  return in;
}

bool SourcePage::isComplete() const {
  const PairCalibrationInputs in = Collect();
  if (in.kind == PairCalibrationInputs::Kind::kRecording) return !in.recording_dir.isEmpty();
  for (int side = 0; side < 2; ++side) {
    if (in.landmark_images[side].isEmpty()) return false;
    if (in.use_board && in.board_folders[side].isEmpty()) return false;
  }
  return true;
}

bool SourcePage::validatePage() {
  const PairCalibrationInputs in = Collect();
  QString problem;
  if (in.kind == PairCalibrationInputs::Kind::kRecording) {
    if (!QFileInfo::exists(QDir(in.recording_dir).filePath(QStringLiteral("recording.yaml"))))
      problem = tr("%1 is not a recording (it has no recording.yaml).").arg(in.recording_dir);
  } else {
    for (int side = 0; side < 2 && problem.isEmpty(); ++side) {
      if (!QFileInfo(in.landmark_images[side]).isFile())
        problem = tr("%1: no such image.").arg(in.landmark_images[side]);
      else if (in.use_board && !QFileInfo(in.board_folders[side]).isDir())
        problem = tr("%1: no such folder.").arg(in.board_folders[side]);
    }
  }
  if (problem.isEmpty() && in.use_board) {
    try {
      in.board.Check();
    } catch (const std::exception& e) {
      problem = QString::fromStdString(e.what());
    }
  }
  ui_->message->setText(problem);
  if (!problem.isEmpty()) return false;
  state_->inputs = in;
  ++state_->generation;
  return true;
}

}  // namespace lookout::gui
