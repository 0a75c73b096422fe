#include "gui/calibration/hull_points_wizard.h"

#include "core/geometry/rig_io.h"
#include "gui/calibration/calibration_inputs.h"
#include "gui/calibration/hull_click_page.h"
#include "gui/calibration/hull_track_page.h"

#include "ui_hull_source_page.h"
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QPushButton>

namespace lookout::gui {

HullSourcePage::HullSourcePage(HullWizardState* state, QWidget* parent)
    : QWizardPage(parent), state_(state), ui_(std::make_unique<Ui::HullSourcePage>()) {
  ui_->setupUi(this);
  ui_->half_px->setValue(state->template_half_px);
  connect(ui_->rig_browse, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Rig file"), ui_->rig->text(),
                                                      tr("Rig files (*.yaml);;All files (*)"));
    if (!path.isEmpty()) ui_->rig->setText(path);
  });
  connect(ui_->recording_browse, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getExistingDirectory(this, tr("Recording"), ui_->recording->text());
    if (!path.isEmpty()) ui_->recording->setText(path);
  });
  for (QLineEdit* edit : {ui_->rig, ui_->recording})
    connect(edit, &QLineEdit::textChanged, this, &HullSourcePage::completeChanged);
  // The recording's own rig is the natural start.
  connect(ui_->recording, &QLineEdit::textChanged, this, [this](const QString& dir) {
    const QString rig = QDir(dir).filePath(QStringLiteral("calibration.yaml"));
    if (ui_->rig->text().isEmpty() && QFileInfo::exists(rig)) ui_->rig->setText(rig);
  });
}

HullSourcePage::~HullSourcePage() = default;

void HullSourcePage::SetRig(const QString& rig_path) { ui_->rig->setText(rig_path); }

void HullSourcePage::SetRecording(const QString& dir, int frame_index) {
  ui_->recording->setText(dir);
  ui_->frame->setValue(frame_index);
}

void HullSourcePage::SetTemplateHalfPx(int half_px) { ui_->half_px->setValue(half_px); }

bool HullSourcePage::isComplete() const {
  return !ui_->rig->text().trimmed().isEmpty() && !ui_->recording->text().trimmed().isEmpty();
}

bool HullSourcePage::validatePage() {
  try {
    StereoRig rig = LoadRig(ui_->rig->text().trimmed().toStdString());
    std::array<cv::Mat, 2> frame =
        ReadRecordingFrame(ui_->recording->text().trimmed().toStdString(), ui_->frame->value());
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
    state_->rig_path = ui_->rig->text().trimmed();
    state_->recording_dir = ui_->recording->text().trimmed();
    state_->frame_index = ui_->frame->value();
    state_->template_half_px = ui_->half_px->value();
    // The rig's own hull points, if any, to be clicked again in this frame.
    if (state_->points.empty()) {
      for (const HullPoint& p : rig.hull_points)
        state_->points.push_back({p.name, p.position_ship_m, {}, {}});
    }
    state_->rig = std::move(rig);
    state_->frame = std::move(frame);
    ++state_->generation;
  } catch (const std::exception& e) {
    ui_->message->setText(QString::fromStdString(e.what()));
    return false;
  }
  ui_->message->clear();
  return true;
}

QString HullSourcePage::message() const { return ui_->message->text(); }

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
