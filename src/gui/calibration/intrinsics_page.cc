#include "gui/calibration/intrinsics_page.h"

#include "gui/calibration/calibration_format.h"
#include "gui/calibration/click_image_view.h"
#include "gui/calibration/coverage_view.h"
#include "gui/display_colors.h"
#include "gui/image_convert.h"

#include "ui_intrinsics_page.h"
#include <QListWidget>
#include <QPushButton>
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
    : QWizardPage(parent), state_(state), side_(side), ui_(std::make_unique<Ui::IntrinsicsPage>()) {
  ui_->setupUi(this);
  setTitle(title().arg(side == Side::kLeft ? tr("left") : tr("right")));
  ui_->image->SetClickable(false);
  ui_->image->SetPlaceholder(tr("Select a view"));
  ui_->splitter->setSizes({260, 700, 300});

  connect(ui_->list, &QListWidget::currentRowChanged, this, &IntrinsicsPage::SelectView);
  connect(ui_->recalibrate, &QPushButton::clicked, this, &IntrinsicsPage::Recalibrate);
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
  ui_->recalibrate->setEnabled(false);
  const PairCalibrationInputs in = state_->inputs;
  if (detect) {
    ui_->list->clear();
    ui_->image->SetImage({});
    images_ = {};
    views_.clear();
    ui_->status->setText(tr("Finding the board…"));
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
    for (int i = 0; i < ui_->list->count() && i < static_cast<int>(job.views.size()); ++i) {
      if (ui_->list->item(i)->checkState() == Qt::Unchecked && job.views[i].found) {
        job.views[i].found = false;
        job.views[i].reason = "left out";
      }
    }
    ui_->status->setText(tr("Calibrating…"));
    busy_ = true;
    watcher_.setFuture(QtConcurrent::run([job, board = in.board]() mutable {
      Calibrate(&job, board);
      return job;
    }));
  }
  ui_->progress_bar->setRange(0, 0);  // busy until the total is known
  poll_.start(100);
  emit completeChanged();
}

void IntrinsicsPage::ShowProgress() {
  const int total = progress_->total;
  if (total > 0) {
    ui_->progress_bar->setRange(0, total);
    ui_->progress_bar->setValue(progress_->done);
    if (progress_->done < total)
      ui_->status->setText(
          tr("Finding the board: view %1 of %2…").arg(progress_->done + 1).arg(total));
    else
      ui_->status->setText(tr("Calibrating from the views found…"));
  }
}

void IntrinsicsPage::OnFinished() {
  poll_.stop();
  busy_ = false;
  Job job = watcher_.result();
  ui_->progress_bar->setRange(0, 1);
  ui_->progress_bar->setValue(1);
  if (!job.images.images.empty()) {
    images_ = std::move(job.images);
    views_ = job.views;
    image_size_ = job.image_size;
  }
  std::optional<BoardCalibration>& board = state_->camera(side_).board;
  board = job.calibration;
  if (!job.error.isEmpty()) {
    ui_->status->setText(
        tr("<span style='color:%1'>%2</span>")
            .arg(ColorsFor(CurrentPalette()).target_lost.name(), job.error.toHtmlEscaped()));
  } else if (board) {
    ui_->status->setText(tr("%1 of %2 views used, RMS %3 px")
                             .arg(board->views_used)
                             .arg(board->views.size())
                             .arg(board->rms_px, 0, 'f', 3));
  }
  ShowResults();
  ui_->recalibrate->setEnabled(!views_.empty());
  emit completeChanged();
}

void IntrinsicsPage::ShowResults() {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const std::optional<BoardCalibration>& board = state_->camera(side_).board;
  const std::vector<BoardView>& shown = board ? board->views : views_;
  const int row = ui_->list->currentRow();
  std::vector<Qt::CheckState> checks;
  for (int i = 0; i < ui_->list->count(); ++i) checks.push_back(ui_->list->item(i)->checkState());
  ui_->list->blockSignals(true);
  ui_->list->clear();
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
    auto* item = new QListWidgetItem(text, ui_->list);
    item->setForeground(color);
    const bool detected = i < views_.size() && views_[i].found;
    item->setFlags(detected ? item->flags() | Qt::ItemIsUserCheckable
                            : item->flags() & ~Qt::ItemIsUserCheckable);
    if (detected) item->setCheckState(i < checks.size() ? checks[i] : Qt::Checked);
  }
  ui_->list->blockSignals(false);
  if (!shown.empty()) SelectView(row >= 0 && row < static_cast<int>(shown.size()) ? row : 0);

  const cv::Mat1i coverage = CornerCoverage(shown, image_size_, kCoverageCellsX, kCoverageCellsY);
  ui_->coverage->SetCoverage(coverage, image_size_);
  ui_->coverage_label->setText(
      tr("%1 % of the image covered").arg(100.0 * CoverageShare(coverage), 0, 'f', 0));
  ui_->result->setText(board ? tr("<b>%1 camera</b><br>%2<br>RMS %3 px over %4 views")
                                   .arg(side_ == Side::kLeft ? tr("Left") : tr("Right"),
                                        IntrinsicsHtml(board->intrinsics, board->distortion))
                                   .arg(board->rms_px, 0, 'f', 3)
                                   .arg(board->views_used)
                             : QString());
}

void IntrinsicsPage::SelectView(int index) {
  if (index < 0 || index >= static_cast<int>(images_.images.size())) return;
  if (ui_->list->currentRow() != index) ui_->list->setCurrentRow(index);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const std::optional<BoardCalibration>& board = state_->camera(side_).board;
  const BoardView& view =
      board && index < static_cast<int>(board->views.size()) ? board->views[index] : views_[index];
  ui_->image->SetImage(MatToQImage(images_.images[index]));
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
  ui_->image->SetMarks(std::move(marks));
}

void IntrinsicsPage::Recalibrate() { Start(false); }

QListWidget* IntrinsicsPage::view_list() const { return ui_->list; }

ClickImageView* IntrinsicsPage::image_view() const { return ui_->image; }

bool IntrinsicsPage::isComplete() const {
  return !busy() && state_->camera(side_).board.has_value();
}

}  // namespace lookout::gui
