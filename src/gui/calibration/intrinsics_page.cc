#include "gui/calibration/intrinsics_page.h"

#include "gui/calibration/calibration_format.h"
#include "gui/calibration/click_image_view.h"
#include "gui/calibration/coverage_view.h"
#include "gui/display_colors.h"
#include "gui/image_convert.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace lookout::gui {
namespace {

constexpr int kCoverageCellsX = 12;
constexpr int kCoverageCellsY = 8;

// Worker: load the camera's images (when `images` is empty) and detect the board in each.
IntrinsicsPage::Job Detect(PairCalibrationInputs in, Side side,
                           std::shared_ptr<IntrinsicsPage::Progress> progress) {
  IntrinsicsPage::Job job;
  try {
    const int s = static_cast<int>(side);
    if (in.kind == PairCalibrationInputs::Kind::kRecording) {
      job.images = ReadRecordingViews(in.recording_dir.toStdString(), in.first_frame, in.frame_step,
                                      in.max_views)[s];
    } else {
      job.images = ReadImages(ListCameraImages(in.board_folders[s].toStdString(), side));
    }
    if (job.images.images.empty()) {
      job.error = QObject::tr("No board images for the %1 camera.").arg(SideName(side));
      return job;
    }
    job.image_size = job.images.images[0].size();
    progress->total = static_cast<int>(job.images.images.size());
    for (size_t i = 0; i < job.images.images.size() && !progress->cancel; ++i) {
      const cv::Mat& image = job.images.images[i];
      BoardView view;
      if (image.size() != job.image_size) {
        view.label = job.images.labels[i];
        view.reason = "not the size of the first image";
      } else {
        view = DetectBoard(image, in.board, {}, job.images.labels[i]);
      }
      job.views.push_back(std::move(view));
      ++progress->done;
    }
  } catch (const std::exception& e) {
    job.error = QString::fromStdString(e.what());
  }
  return job;
}

// Worker: CalibrateBoard over the views found.
void Calibrate(IntrinsicsPage::Job* job, const BoardSpec& board) {
  try {
    job->calibration = CalibrateBoard(job->views, board, job->image_size);
  } catch (const std::exception& e) {
    job->error = QString::fromStdString(e.what());
  }
}

}  // namespace

IntrinsicsPage::IntrinsicsPage(PairCalibrationState* state, Side side, QWidget* parent)
    : QWizardPage(parent), state_(state), side_(side) {
  const QString camera = side == Side::kLeft ? tr("left") : tr("right");
  setTitle(tr("Intrinsics of the %1 camera").arg(camera));
  setSubTitle(
      tr("The board is found in each image and the camera calibrated from the views "
         "(Zhang). Views that fit badly are left out; untick others to leave them out."));
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("status"));
  progress_bar_ = new QProgressBar(this);
  progress_bar_->setMaximumWidth(260);
  recalibrate_ = new QPushButton(tr("Calibrate again"), this);
  recalibrate_->setEnabled(false);
  top->addWidget(status_, 1);
  top->addWidget(progress_bar_);
  top->addWidget(recalibrate_);
  layout->addLayout(top);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  list_ = new QListWidget(splitter);
  list_->setMinimumWidth(250);
  list_->setWordWrap(true);
  image_ = new ClickImageView(splitter);
  image_->SetClickable(false);
  image_->SetPlaceholder(tr("Select a view"));
  auto* side_panel = new QWidget(splitter);
  auto* side_layout = new QVBoxLayout(side_panel);
  side_layout->setContentsMargins(0, 0, 0, 0);
  side_layout->addWidget(
      new QLabel(tr("<b>Corners seen</b> (empty cells: hold the board there)"), side_panel));
  coverage_ = new CoverageView(side_panel);
  side_layout->addWidget(coverage_);
  coverage_label_ = new QLabel(side_panel);
  side_layout->addWidget(coverage_label_);
  result_ = new QLabel(side_panel);
  result_->setObjectName(QStringLiteral("result"));
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  result_->setWordWrap(true);
  side_layout->addWidget(result_);
  side_layout->addStretch(1);
  splitter->addWidget(list_);
  splitter->addWidget(image_);
  splitter->addWidget(side_panel);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({260, 700, 300});
  layout->addWidget(splitter, 1);

  connect(list_, &QListWidget::currentRowChanged, this, &IntrinsicsPage::SelectView);
  connect(recalibrate_, &QPushButton::clicked, this, &IntrinsicsPage::Recalibrate);
  connect(&watcher_, &QFutureWatcher<Job>::finished, this, &IntrinsicsPage::OnFinished);
  connect(&poll_, &QTimer::timeout, this, &IntrinsicsPage::ShowProgress);
}

IntrinsicsPage::~IntrinsicsPage() {
  // The worker holds its own copies; waiting costs at most one detection.
  if (progress_) progress_->cancel = true;
  watcher_.waitForFinished();
}

void IntrinsicsPage::initializePage() {
  if (generation_ == state_->generation) return;  // same images: keep the results
  generation_ = state_->generation;
  state_->camera(side_).board.reset();
  Start(true);
}

void IntrinsicsPage::Start(bool detect) {
  if (progress_) progress_->cancel = true;
  watcher_.waitForFinished();
  progress_ = std::make_shared<Progress>();
  recalibrate_->setEnabled(false);
  const PairCalibrationInputs in = state_->inputs;
  if (detect) {
    list_->clear();
    image_->SetImage({});
    images_ = {};
    views_.clear();
    status_->setText(tr("Finding the board…"));
    auto progress = progress_;
    const Side side = side_;
    busy_ = true;
    watcher_.setFuture(QtConcurrent::run([in, side, progress] {
      Job job = Detect(in, side, progress);
      if (job.error.isEmpty() && !progress->cancel) Calibrate(&job, in.board);
      return job;
    }));
  } else {
    // Again from the detections, without the views the user unticked.
    Job job;
    job.image_size = image_size_;
    job.views = views_;
    for (int i = 0; i < list_->count() && i < static_cast<int>(job.views.size()); ++i) {
      if (list_->item(i)->checkState() == Qt::Unchecked && job.views[i].found) {
        job.views[i].found = false;
        job.views[i].reason = "left out";
      }
    }
    status_->setText(tr("Calibrating…"));
    busy_ = true;
    watcher_.setFuture(QtConcurrent::run([job, board = in.board]() mutable {
      Calibrate(&job, board);
      return job;
    }));
  }
  progress_bar_->setRange(0, 0);  // busy until the total is known
  poll_.start(100);
  emit completeChanged();
}

void IntrinsicsPage::ShowProgress() {
  const int total = progress_->total;
  if (total > 0) {
    progress_bar_->setRange(0, total);
    progress_bar_->setValue(progress_->done);
    if (progress_->done < total)
      status_->setText(tr("Finding the board: view %1 of %2…").arg(progress_->done + 1).arg(total));
    else
      status_->setText(tr("Calibrating from the views found…"));
  }
}

void IntrinsicsPage::OnFinished() {
  poll_.stop();
  busy_ = false;
  Job job = watcher_.result();
  progress_bar_->setRange(0, 1);
  progress_bar_->setValue(1);
  if (!job.images.images.empty()) {
    images_ = std::move(job.images);
    views_ = job.views;
    image_size_ = job.image_size;
  }
  std::optional<BoardCalibration>& board = state_->camera(side_).board;
  board = job.calibration;
  if (!job.error.isEmpty()) {
    status_->setText(
        tr("<span style='color:%1'>%2</span>")
            .arg(ColorsFor(CurrentPalette()).target_lost.name(), job.error.toHtmlEscaped()));
  } else if (board) {
    status_->setText(tr("%1 of %2 views used, RMS %3 px")
                         .arg(board->views_used)
                         .arg(board->views.size())
                         .arg(board->rms_px, 0, 'f', 3));
  }
  ShowResults();
  recalibrate_->setEnabled(!views_.empty());
  emit completeChanged();
}

void IntrinsicsPage::ShowResults() {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const std::optional<BoardCalibration>& board = state_->camera(side_).board;
  const std::vector<BoardView>& shown = board ? board->views : views_;
  const int row = list_->currentRow();
  std::vector<Qt::CheckState> checks;
  for (int i = 0; i < list_->count(); ++i) checks.push_back(list_->item(i)->checkState());
  list_->blockSignals(true);
  list_->clear();
  for (size_t i = 0; i < shown.size(); ++i) {
    const BoardView& v = shown[i];
    QString text;
    QColor color = palette().color(QPalette::Text);
    if (v.found && v.rejected) {
      text =
          tr("%1\nrejected: %2 px").arg(QString::fromStdString(v.label)).arg(v.rms_px, 0, 'f', 2);
      color = colors.target_lost;
    } else if (v.found) {
      text = tr("%1\n%2 corners, RMS %3 px")
                 .arg(QString::fromStdString(v.label))
                 .arg(v.corners.size())
                 .arg(v.rms_px, 0, 'f', 2);
    } else {
      text = tr("%1\n%2").arg(QString::fromStdString(v.label),
                              QString::fromStdString(v.reason.empty() ? "no board" : v.reason));
      color = colors.target_acquiring;
    }
    auto* item = new QListWidgetItem(text, list_);
    item->setForeground(color);
    const bool detected = i < views_.size() && views_[i].found;
    item->setFlags(detected ? item->flags() | Qt::ItemIsUserCheckable
                            : item->flags() & ~Qt::ItemIsUserCheckable);
    if (detected) item->setCheckState(i < checks.size() ? checks[i] : Qt::Checked);
  }
  list_->blockSignals(false);
  if (!shown.empty()) SelectView(row >= 0 && row < static_cast<int>(shown.size()) ? row : 0);

  const cv::Mat1i coverage = CornerCoverage(shown, image_size_, kCoverageCellsX, kCoverageCellsY);
  coverage_->SetCoverage(coverage, image_size_);
  coverage_label_->setText(
      tr("%1 % of the image covered").arg(100.0 * CoverageShare(coverage), 0, 'f', 0));
  result_->setText(board ? tr("<b>%1 camera</b><br>%2<br>RMS %3 px over %4 views")
                               .arg(side_ == Side::kLeft ? tr("Left") : tr("Right"),
                                    IntrinsicsHtml(board->intrinsics, board->distortion))
                               .arg(board->rms_px, 0, 'f', 3)
                               .arg(board->views_used)
                         : QString());
}

void IntrinsicsPage::SelectView(int index) {
  if (index < 0 || index >= static_cast<int>(images_.images.size())) return;
  if (list_->currentRow() != index) list_->setCurrentRow(index);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const std::optional<BoardCalibration>& board = state_->camera(side_).board;
  const BoardView& view =
      board && index < static_cast<int>(board->views.size()) ? board->views[index] : views_[index];
  image_->SetImage(MatToQImage(images_.images[index]));
  std::vector<ClickImageView::Mark> marks;
  const QColor color = view.rejected ? colors.target_lost : colors.match;
  for (size_t i = 0; i < view.corners.size(); ++i) {
    ClickImageView::Mark mark;
    mark.image_px = QPointF(view.corners[i].x, view.corners[i].y);
    mark.color = color;
    // The first corner as a square: it shows which way round the board was found.
    mark.shape = i == 0 ? ClickImageView::Mark::Shape::kSquare : ClickImageView::Mark::Shape::kDot;
    marks.push_back(mark);
  }
  image_->SetMarks(std::move(marks));
}

void IntrinsicsPage::Recalibrate() { Start(false); }

bool IntrinsicsPage::isComplete() const {
  return !busy() && state_->camera(side_).board.has_value();
}

}  // namespace lookout::gui
