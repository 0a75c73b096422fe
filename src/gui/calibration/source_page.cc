#include "gui/calibration/source_page.h"

#include "gui/calibration/calibration_inputs.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace lookout::gui {

SourcePage::SourcePage(PairCalibrationState* state, QWidget* parent)
    : QWizardPage(parent), state_(state) {
  setTitle(tr("Images"));
  setSubTitle(
      tr("Where each camera's board images and its view of the surveyed points come from."));
  auto* layout = new QVBoxLayout(this);

  auto* source = new QGroupBox(tr("Source"), this);
  auto* source_layout = new QVBoxLayout(source);
  folders_radio_ = new QRadioButton(tr("Image files (a folder per camera, or one folder with "
                                       "left*/right* names)"),
                                    source);
  recording_radio_ = new QRadioButton(tr("A recording (frames of both cameras)"), source);
  // Live cameras: the board and the points are taken from a recording of them, made first.
  auto* live = new QWidget(source);
  auto* live_layout = new QHBoxLayout(live);
  live_layout->setContentsMargins(0, 0, 0, 0);
  auto* live_text = new QLabel(tr("Live cameras: connect and record them showing the board and "
                                  "the surveyed points, then choose that recording above."),
                               live);
  live_text->setWordWrap(true);
  auto* connect_cameras = new QPushButton(tr("Connect cameras…"), live);
  connect_cameras->setObjectName(QStringLiteral("connect_cameras"));
  connect(connect_cameras, &QPushButton::clicked, this, &SourcePage::ConnectCamerasRequested);
  live_layout->addWidget(live_text, 1);
  live_layout->addWidget(connect_cameras);
  folders_radio_->setChecked(true);
  source_layout->addWidget(folders_radio_);
  auto* folder_form = new QFormLayout;
  folder_form->setContentsMargins(24, 0, 0, 0);
  for (int side = 0; side < 2; ++side) {
    const QString name = side == 0 ? tr("left") : tr("right");
    QWidget* board_row =
        MakeFolderRow(&board_folder_[side], true, tr("Board images, %1 camera").arg(name));
    QWidget* landmark_row = MakeFolderRow(&landmark_image_[side], false,
                                          tr("Surveyed points image, %1 camera").arg(name));
    folder_form->addRow(tr("Board images, %1:").arg(name), board_row);
    folder_form->addRow(tr("Points image, %1:").arg(name), landmark_row);
    folder_widgets_ << board_row << landmark_row;
  }
  source_layout->addLayout(folder_form);
  source_layout->addWidget(recording_radio_);
  auto* recording_form = new QFormLayout;
  recording_form->setContentsMargins(24, 0, 0, 0);
  QWidget* recording_row = MakeFolderRow(&recording_, true, tr("Recording folder"));
  recording_form->addRow(tr("Recording:"), recording_row);
  auto* frames = new QWidget(source);
  auto* frames_layout = new QHBoxLayout(frames);
  frames_layout->setContentsMargins(0, 0, 0, 0);
  first_frame_ = new QSpinBox(frames);
  first_frame_->setRange(0, 10'000'000);
  frame_step_ = new QSpinBox(frames);
  frame_step_->setRange(1, 10'000);
  frame_step_->setValue(10);
  max_views_ = new QSpinBox(frames);
  max_views_->setRange(3, 200);
  max_views_->setValue(30);
  frames_layout->addWidget(new QLabel(tr("from frame"), frames));
  frames_layout->addWidget(first_frame_);
  frames_layout->addWidget(new QLabel(tr("every"), frames));
  frames_layout->addWidget(frame_step_);
  frames_layout->addWidget(new QLabel(tr("frames, at most"), frames));
  frames_layout->addWidget(max_views_);
  frames_layout->addWidget(new QLabel(tr("views"), frames));
  frames_layout->addStretch(1);
  recording_form->addRow(tr("Board views:"), frames);
  landmark_frame_ = new QSpinBox(source);
  landmark_frame_->setRange(0, 10'000'000);
  auto* landmark_row = new QWidget(source);
  auto* landmark_layout = new QHBoxLayout(landmark_row);
  landmark_layout->setContentsMargins(0, 0, 0, 0);
  landmark_layout->addWidget(landmark_frame_);
  landmark_layout->addStretch(1);
  recording_form->addRow(tr("Points clicked in frame:"), landmark_row);
  recording_widgets_ << recording_row << frames << landmark_row;
  source_layout->addLayout(recording_form);
  source_layout->addWidget(live);
  layout->addWidget(source);

  auto* board = new QGroupBox(tr("Calibration board"), this);
  auto* board_form = new QFormLayout(board);
  board_form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  use_board_ = new QCheckBox(
      tr("Intrinsics from board images (else from the surveyed points alone)"), board);
  use_board_->setChecked(true);
  board_form->addRow(use_board_);
  board_kind_ = new QComboBox(board);
  board_kind_->addItem(tr("Chessboard (inner corners)"));
  board_kind_->addItem(tr("ChArUco (squares)"));
  board_cols_ = new QSpinBox(board);
  board_cols_->setRange(2, 60);
  board_cols_->setValue(BoardSpec{}.cols);
  board_rows_ = new QSpinBox(board);
  board_rows_->setRange(2, 60);
  board_rows_->setValue(BoardSpec{}.rows);
  square_mm_ = new QDoubleSpinBox(board);
  square_mm_->setRange(1.0, 1000.0);
  square_mm_->setDecimals(1);
  square_mm_->setSuffix(tr(" mm"));
  square_mm_->setValue(BoardSpec{}.square_m * 1000.0);
  for (QWidget* w : std::initializer_list<QWidget*>{board_cols_, board_rows_, square_mm_})
    w->setMinimumWidth(110);
  board_form->addRow(tr("Kind:"), board_kind_);
  board_form->addRow(tr("Columns:"), board_cols_);
  board_form->addRow(tr("Rows:"), board_rows_);
  board_form->addRow(tr("Square:"), square_mm_);
  board_widgets_ << board_kind_ << board_cols_ << board_rows_ << square_mm_;
  layout->addWidget(board);

  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setObjectName(QStringLiteral("message"));
  layout->addWidget(message_);
  layout->addStretch(1);

  for (QRadioButton* radio : {folders_radio_, recording_radio_}) {
    connect(radio, &QRadioButton::toggled, this, [this] { UpdateEnabled(); });
  }
  connect(use_board_, &QCheckBox::toggled, this, [this] { UpdateEnabled(); });
  UpdateEnabled();
}

QWidget* SourcePage::MakeFolderRow(QLineEdit** edit, bool folder, const QString& title) {
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  *edit = new QLineEdit(row);
  auto* browse = new QPushButton(tr("Browse…"), row);
  layout->addWidget(*edit, 1);
  layout->addWidget(browse);
  QLineEdit* line = *edit;
  connect(line, &QLineEdit::textChanged, this, &SourcePage::completeChanged);
  connect(browse, &QPushButton::clicked, this, [this, line, folder, title] {
    const QString start = line->text().isEmpty() ? QDir::homePath() : line->text();
    const QString path =
        folder ? QFileDialog::getExistingDirectory(this, title, start)
               : QFileDialog::getOpenFileName(this, title, start,
                                              tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)"));
    if (!path.isEmpty()) line->setText(path);
  });
  return row;
}

void SourcePage::UpdateEnabled() {
  const bool folders = folders_radio_->isChecked();
  for (QWidget* w : folder_widgets_) w->setEnabled(folders);
  for (QWidget* w : recording_widgets_) w->setEnabled(!folders);
  for (QWidget* w : board_widgets_) w->setEnabled(use_board_->isChecked());
  // Board image folders mean nothing without a board.
  for (QLineEdit* edit : board_folder_)
    edit->parentWidget()->setEnabled(folders && use_board_->isChecked());
  emit completeChanged();
}

void SourcePage::SetImageFolders(const QString& left, const QString& right) {
  folders_radio_->setChecked(true);
  board_folder_[0]->setText(left);
  board_folder_[1]->setText(right);
}

void SourcePage::SetLandmarkImages(const QString& left, const QString& right) {
  folders_radio_->setChecked(true);
  landmark_image_[0]->setText(left);
  landmark_image_[1]->setText(right);
}

void SourcePage::SetRecording(const QString& dir, int landmark_frame) {
  recording_radio_->setChecked(true);
  recording_->setText(dir);
  landmark_frame_->setValue(landmark_frame);
}

void SourcePage::SetBoard(const BoardSpec& board) {
  board_kind_->setCurrentIndex(board.kind == BoardSpec::Kind::kCharuco ? 1 : 0);
  board_cols_->setValue(board.cols);
  board_rows_->setValue(board.rows);
  square_mm_->setValue(board.square_m * 1000.0);
}

void SourcePage::SetUseBoard(bool use) { use_board_->setChecked(use); }

PairCalibrationInputs SourcePage::Collect() const {
  PairCalibrationInputs in;
  in.kind = folders_radio_->isChecked() ? PairCalibrationInputs::Kind::kImageFolders
                                        : PairCalibrationInputs::Kind::kRecording;
  for (int side = 0; side < 2; ++side) {
    in.board_folders[side] = board_folder_[side]->text().trimmed();
    in.landmark_images[side] = landmark_image_[side]->text().trimmed();
  }
  in.recording_dir = recording_->text().trimmed();
  in.first_frame = first_frame_->value();
  in.frame_step = frame_step_->value();
  in.max_views = max_views_->value();
  in.landmark_frame = landmark_frame_->value();
  in.use_board = use_board_->isChecked();
  in.board.kind =
      board_kind_->currentIndex() == 1 ? BoardSpec::Kind::kCharuco : BoardSpec::Kind::kChessboard;
  in.board.cols = board_cols_->value();
  in.board.rows = board_rows_->value();
  in.board.square_m = square_mm_->value() / 1000.0;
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
  message_->setText(problem);
  if (!problem.isEmpty()) return false;
  state_->inputs = in;
  ++state_->generation;
  return true;
}

}  // namespace lookout::gui
