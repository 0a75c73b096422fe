#include "gui/calibration/hull_track_page.h"

#include "core/io/recording.h"
#include "gui/calibration/line_plot.h"
#include "gui/display_colors.h"

#include <cmath>

#include "ui_hull_track_page.h"
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QtConcurrent>

namespace lookout::gui {
namespace {

// Worker: the tracker over the recording's frames, in order (it searches near the last place).
HullTrackPage::Job Track(StereoRig rig, HullTemplates templates, std::string recording_dir,
                         std::shared_ptr<HullTrackPage::Progress> progress) {
  HullTrackPage::Job job;
  try {
    HullPointTracker tracker(rig, templates);
    RecordingReader reader(recording_dir);
    const int total =
        static_cast<int>(std::min<int64_t>(reader.frame_count(), HullTrackPage::kMaxFrames));
    progress->total = total;
    StereoFrame frame;
    const HullPointOptions options;
    for (int i = 0; i < total && !progress->cancel && reader.ReadNext(&frame); ++i) {
      job.rotations.push_back(tracker.Update(frame, options));
      ++progress->done;
    }
  } catch (const std::exception& e) {
    job.error = QString::fromStdString(e.what());
  }
  return job;
}

QString Phi(const CameraRotation& r) {
  if (!r.has_phi()) return QObject::tr("—");
  return QStringLiteral("%1, %2, %3")
      .arg(r.phi_deg.x(), 0, 'f', 3)
      .arg(r.phi_deg.y(), 0, 'f', 3)
      .arg(r.phi_deg.z(), 0, 'f', 3);
}

int Found(const CameraRotation& r) {
  int n = 0;
  for (const HullPointFix& p : r.points) n += p.used;
  return n;
}

}  // namespace

HullTrackPage::HullTrackPage(HullWizardState* state, QWidget* parent)
    : QWizardPage(parent), state_(state), ui_(std::make_unique<Ui::HullTrackPage>()) {
  ui_->setupUi(this);
  setFinalPage(true);
  QTableWidget* table = ui_->table;
  table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  ui_->plot->SetAxes(QString(), tr("°"), 1.0, false);
  ui_->splitter->setSizes({680, 640});

  connect(ui_->browse, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Rig file"), ui_->path->text(),
                                                      tr("Rig files (*.yaml);;All files (*)"));
    if (!path.isEmpty()) ui_->path->setText(path);
  });
  connect(ui_->save, &QPushButton::clicked, this, [this] { SaveTo(ui_->path->text().trimmed()); });
  connect(ui_->apply, &QPushButton::clicked, this, [this] {
    if (saved_path_.isEmpty() && !SaveTo(ui_->path->text().trimmed())) return;
    emit ApplyRequested(saved_path_);
  });
  connect(&watcher_, &QFutureWatcher<Job>::finished, this, &HullTrackPage::OnFinished);
  connect(&poll_, &QTimer::timeout, this, [this] {
    if (progress_->total > 0) {
      ui_->progress_bar->setRange(0, progress_->total);
      ui_->progress_bar->setValue(progress_->done);
      ui_->status->setText(
          tr("Tracking: frame %1 of %2…").arg(progress_->done).arg(progress_->total));
    }
  });
}

HullTrackPage::~HullTrackPage() { Stop(); }

void HullTrackPage::Stop() {
  if (progress_) progress_->cancel = true;
  watcher_.waitForFinished();  // at most one frame's work
}

void HullTrackPage::initializePage() {
  Stop();
  rotations_.clear();
  ui_->table->setRowCount(0);
  ui_->summary->clear();
  ui_->message->clear();
  saved_path_.clear();
  // Next to the rig it extends, not over it: the original stays as it was.
  const QFileInfo rig(state_->rig_path);
  if (ui_->path->text().isEmpty())
    ui_->path->setText(rig.dir().filePath(rig.completeBaseName() + QStringLiteral("_hull.yaml")));
  StereoRig rig_with_points;
  HullTemplates templates;
  try {
    rig_with_points = RigWithHullPoints(*state_);
    templates = TemplatesOf(*state_);
  } catch (const std::exception& e) {
    ui_->status->setText(QString::fromStdString(e.what()));
    return;
  }
  progress_ = std::make_shared<Progress>();
  ui_->progress_bar->setRange(0, 0);
  ui_->status->setText(tr("Tracking…"));
  busy_ = true;
  watcher_.setFuture(QtConcurrent::run(Track, rig_with_points, templates,
                                       state_->recording_dir.toStdString(), progress_));
  poll_.start(100);
}

void HullTrackPage::cleanupPage() { Stop(); }

void HullTrackPage::OnFinished() {
  poll_.stop();
  busy_ = false;
  Job job = watcher_.result();
  rotations_ = std::move(job.rotations);
  ui_->progress_bar->setRange(0, 1);
  ui_->progress_bar->setValue(1);
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  ui_->table->setRowCount(static_cast<int>(rotations_.size()));
  for (int i = 0; i < static_cast<int>(rotations_.size()); ++i) {
    const auto& r = rotations_[i];
    const QStringList cells = {
        QString::number(i), Phi(r[0]),
        r[0].measured ? tr("%1, %2").arg(Found(r[0])).arg(r[0].rms_px, 0, 'f', 3) : tr("held"),
        Phi(r[1]),
        r[1].measured ? tr("%1, %2").arg(Found(r[1])).arg(r[1].rms_px, 0, 'f', 3) : tr("held")};
    for (int c = 0; c < 5; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if ((c == 2 && !r[0].measured) || (c == 4 && !r[1].measured))
        item->setForeground(colors.target_lost);
      ui_->table->setItem(i, c, item);
    }
  }
  if (!job.error.isEmpty()) {
    ui_->status->setText(job.error);
  } else {
    ui_->status->setText(tr("%1 frames tracked").arg(rotations_.size()));
  }
  ShowSummary();
}

void HullTrackPage::ShowSummary() {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  std::vector<LinePlot::Series> series = {
      {tr("left φx"), colors.salient_rising, {}, Qt::DashLine},
      {tr("left φy"), colors.salient_rising, {}, Qt::SolidLine},
      {tr("right φx"), colors.salient_falling, {}, Qt::DashLine},
      {tr("right φy"), colors.salient_falling, {}, Qt::SolidLine}};
  const int frames = static_cast<int>(rotations_.size());
  ui_->plot->SetAxes(QString(), tr("°"), std::max(1.0, std::ceil(frames / 8.0)), false);
  for (int i = 0; i < frames; ++i) {
    for (int s = 0; s < 2; ++s) {
      const CameraRotation& r = rotations_[i][s];
      if (!r.measured) continue;
      const Eigen::Vector3d change = r.phi_deg - state_->rig.camera(static_cast<Side>(s)).phi_deg;
      series[2 * s].points.emplace_back(i, change.x());
      series[2 * s + 1].points.emplace_back(i, change.y());
    }
  }
  ui_->plot->SetSeries(std::move(series));
  QStringList lines;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& r : rotations_) {
      if (!r[s].measured) continue;
      sum += r[s].phi_deg;
      sum2 += r[s].phi_deg.cwiseProduct(r[s].phi_deg);
      ++n;
    }
    if (n == 0) {
      lines << tr("%1: never measured").arg(SideName(side));
      continue;
    }
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Vector3d sd = (sum2 / n - mean.cwiseProduct(mean)).cwiseMax(0.0).cwiseSqrt();
    const Eigen::Vector3d& calibrated = state_->rig.camera(side).phi_deg;
    lines << tr("%1: measured in %2 of %3 frames; φ mean %4, %5, %6° (calibrated %7, %8, %9°), "
                "s.d. %10, %11, %12°")
                 .arg(SideName(side))
                 .arg(n)
                 .arg(rotations_.size())
                 .arg(mean.x(), 0, 'f', 3)
                 .arg(mean.y(), 0, 'f', 3)
                 .arg(mean.z(), 0, 'f', 3)
                 .arg(calibrated.x(), 0, 'f', 3)
                 .arg(calibrated.y(), 0, 'f', 3)
                 .arg(calibrated.z(), 0, 'f', 3)
                 .arg(sd.x(), 0, 'f', 4)
                 .arg(sd.y(), 0, 'f', 4)
                 .arg(sd.z(), 0, 'f', 4);
  }
  ui_->summary->setText(lines.join(QStringLiteral("<br>")));
}

bool HullTrackPage::SaveTo(const QString& rig_path) {
  if (rig_path.isEmpty()) {
    ui_->message->setText(tr("Choose where to save the rig first."));
    return false;
  }
  try {
    SaveRigWithTemplates(*state_, rig_path.toStdString());
  } catch (const std::exception& e) {
    ui_->message->setText(QString::fromStdString(e.what()));
    return false;
  }
  saved_path_ = rig_path;
  ui_->path->setText(rig_path);
  ui_->message->setText(tr("Saved %1 with %2 hull points and their templates beside it")
                            .arg(QDir::toNativeSeparators(rig_path))
                            .arg(RigWithHullPoints(*state_).hull_points.size()));
  return true;
}

QString HullTrackPage::message() const { return ui_->message->text(); }

QTableWidget* HullTrackPage::table() const { return ui_->table; }

LinePlot* HullTrackPage::plot() const { return ui_->plot; }

}  // namespace lookout::gui
