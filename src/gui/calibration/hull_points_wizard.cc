#include "gui/calibration/hull_points_wizard.h"

#include "core/geometry/rig_io.h"
#include "gui/calibration/calibration_inputs.h"
#include "gui/calibration/hull_click_page.h"
#include "gui/calibration/hull_track_page.h"

#include <functional>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace lookout::gui {
namespace {

QWidget* BrowseRow(QWidget* parent, QLineEdit* edit, const std::function<QString()>& choose) {
  auto* row = new QWidget(parent);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* browse = new QPushButton(QObject::tr("Browse…"), row);
  layout->addWidget(edit, 1);
  layout->addWidget(browse);
  QObject::connect(browse, &QPushButton::clicked, edit, [edit, choose] {
    const QString path = choose();
    if (!path.isEmpty()) edit->setText(path);
  });
  return row;
}

}  // namespace

HullSourcePage::HullSourcePage(HullWizardState* state, QWidget* parent)
    : QWizardPage(parent), state_(state) {
  setTitle(tr("Rig and recording"));
  setSubTitle(
      tr("Hull points are clicked in one frame of the recording, which gives their "
         "templates, then tracked over the whole recording."));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  rig_ = new QLineEdit(this);
  recording_ = new QLineEdit(this);
  form->addRow(tr("Rig file:"), BrowseRow(this, rig_, [this] {
                 return QFileDialog::getOpenFileName(this, tr("Rig file"), rig_->text(),
                                                     tr("Rig files (*.yaml);;All files (*)"));
               }));
  form->addRow(tr("Recording:"), BrowseRow(this, recording_, [this] {
                 return QFileDialog::getExistingDirectory(this, tr("Recording"),
                                                          recording_->text());
               }));
  frame_ = new QSpinBox(this);
  frame_->setRange(0, 10'000'000);
  half_px_ = new QSpinBox(this);
  half_px_->setRange(4, 60);
  half_px_->setValue(state->template_half_px);
  half_px_->setSuffix(tr(" px"));
  half_px_->setToolTip(
      tr("Half side of each template: it should cover the mark only, no sea or sky"));
  form->addRow(tr("Click in frame:"), frame_);
  form->addRow(tr("Template half side:"), half_px_);
  form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
  layout->addLayout(form);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  layout->addWidget(message_);
  layout->addStretch(1);
  for (QLineEdit* edit : {rig_, recording_})
    connect(edit, &QLineEdit::textChanged, this, &HullSourcePage::completeChanged);
  // The recording's own rig is the natural start.
  connect(recording_, &QLineEdit::textChanged, this, [this](const QString& dir) {
    const QString rig = QDir(dir).filePath(QStringLiteral("calibration.yaml"));
    if (rig_->text().isEmpty() && QFileInfo::exists(rig)) rig_->setText(rig);
  });
}

void HullSourcePage::SetRig(const QString& rig_path) { rig_->setText(rig_path); }

void HullSourcePage::SetRecording(const QString& dir, int frame_index) {
  recording_->setText(dir);
  frame_->setValue(frame_index);
}

void HullSourcePage::SetTemplateHalfPx(int half_px) { half_px_->setValue(half_px); }

bool HullSourcePage::isComplete() const {
  return !rig_->text().trimmed().isEmpty() && !recording_->text().trimmed().isEmpty();
}

bool HullSourcePage::validatePage() {
  try {
    StereoRig rig = LoadRig(rig_->text().trimmed().toStdString());
    std::array<cv::Mat, 2> frame =
        ReadRecordingFrame(recording_->text().trimmed().toStdString(), frame_->value());
    for (Side side : {Side::kLeft, Side::kRight}) {
      const Intrinsics& k = rig.camera(side).intrinsics;
      const cv::Mat& image = frame[static_cast<int>(side)];
      if (k.width_px != image.cols || k.height_px != image.rows) {
        throw std::runtime_error(
            tr("The rig's %1 camera is %2×%3 px, the recording's images %4×%5 px.")
                .arg(SideName(side))
                .arg(k.width_px)
                .arg(k.height_px)
                .arg(image.cols)
                .arg(image.rows)
                .toStdString());
      }
    }
    state_->rig_path = rig_->text().trimmed();
    state_->recording_dir = recording_->text().trimmed();
    state_->frame_index = frame_->value();
    state_->template_half_px = half_px_->value();
    // The rig's own hull points, if any, to be clicked again in this frame.
    if (state_->points.empty()) {
      for (const HullPoint& p : rig.hull_points)
        state_->points.push_back({p.name, p.position_ship_m, {}, {}});
    }
    state_->rig = std::move(rig);
    state_->frame = std::move(frame);
    ++state_->generation;
  } catch (const std::exception& e) {
    message_->setText(QString::fromStdString(e.what()));
    return false;
  }
  message_->clear();
  return true;
}

QString HullSourcePage::message() const { return message_->text(); }

HullPointsWizard::HullPointsWizard(const QString& recording_dir, const QString& rig_path,
                                   QWidget* parent)
    : QWizard(parent) {
  setWindowTitle(tr("Hull points"));
  setWizardStyle(QWizard::ClassicStyle);  // drawn from the application palette
  setOption(QWizard::NoBackButtonOnStartPage, true);
  source_ = new HullSourcePage(&state_, this);
  if (!rig_path.isEmpty()) source_->SetRig(rig_path);
  if (!recording_dir.isEmpty()) source_->SetRecording(recording_dir);
  setPage(kSource, source_);
  for (Side side : {Side::kLeft, Side::kRight}) {
    click_[static_cast<int>(side)] = new HullClickPage(&state_, side, this);
  }
  setPage(kClickLeft, click_[0]);
  setPage(kClickRight, click_[1]);
  track_ = new HullTrackPage(&state_, this);
  setPage(kTrack, track_);
  connect(track_, &HullTrackPage::ApplyRequested, this, &HullPointsWizard::RigApplied);
  resize(1400, 900);
}

}  // namespace lookout::gui
