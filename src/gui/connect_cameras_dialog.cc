#include "gui/connect_cameras_dialog.h"

#include "core/geometry/rig_io.h"
#include "gui/camera_probe.h"
#include "gui/display_colors.h"
#include "gui/dispose_later.h"
#include "gui/image_convert.h"
#include "gui/settings.h"

#include <cmath>
#include <exception>

#include "ui_connect_cameras_dialog.h"
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QSettings>

namespace lookout::gui {
namespace {

constexpr int kPollMs = 250;
constexpr int kMinPairsForOffset = 3;

QString SideTitle(Side side) {
  return side == Side::kLeft ? QObject::tr("left") : QObject::tr("right");
}

QString Size(const cv::Size& size) {
  return QStringLiteral("%1×%2 px").arg(size.width).arg(size.height);
}

QString Warning(const QString& text) {
  return QStringLiteral("<span style='color:%1'>%2</span>")
      .arg(ColorsFor(CurrentPalette()).target_lost.name(), text.toHtmlEscaped());
}

}  // namespace

ConnectCamerasDialog::ConnectCamerasDialog(QWidget* parent)
    : QDialog(parent),
      ui_(std::make_unique<Ui::ConnectCamerasDialog>()),
      pairing_(std::make_shared<ProbePairing>()) {
  qRegisterMetaType<LiveConnection>();
  ui_->setupUi(this);
  SetUpCamera(Side::kLeft, ui_->left_spec, ui_->left_test_button, ui_->left_preview,
              ui_->left_test);
  SetUpCamera(Side::kRight, ui_->right_spec, ui_->right_test_button, ui_->right_preview,
              ui_->right_test);
  connect_ = ui_->buttons->addButton(tr("Connect"), QDialogButtonBox::AcceptRole);
  connect(ui_->buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(connect_, &QPushButton::clicked, this, &ConnectCamerasDialog::OnConnect);
  connect(ui_->browse, &QPushButton::clicked, this, &ConnectCamerasDialog::ChooseRig);
  connect(ui_->rig, &QLineEdit::textChanged, this, [this] { LoadRigSize(); });

  QSettings settings;
  SetConnection({settings.value(settings::kLiveLeftSpec).toString(),
                 settings.value(settings::kLiveRightSpec).toString(),
                 settings.value(settings::kLiveRig).toString(),
                 {}});
  connect(&poll_, &QTimer::timeout, this, &ConnectCamerasDialog::Poll);
  poll_.start(kPollMs);
  Poll();
}

ConnectCamerasDialog::~ConnectCamerasDialog() {
  for (Side side : {Side::kLeft, Side::kRight}) StopTest(side);
}

void ConnectCamerasDialog::SetUpCamera(Side side, QComboBox* spec, QPushButton* test,
                                       QLabel* preview, QLabel* info) {
  Camera& camera = cameras_[static_cast<int>(side)];
  camera.spec = spec;
  camera.test = test;
  camera.preview = preview;
  camera.info = info;
  spec->addItems(QSettings().value(settings::kRecentCameraSpecs).toStringList());
  spec->setCurrentText(QString());
  preview->setFixedSize(CameraProbe::kPreviewSize.width, CameraProbe::kPreviewSize.height);
  info->setMinimumWidth(CameraProbe::kPreviewSize.width);
  connect(test, &QPushButton::clicked, this, [this, side] {
    if (cameras_[static_cast<int>(side)].probe) {
      StopTest(side);
      Poll();
    } else {
      Test(side);
    }
  });
  connect(spec, &QComboBox::currentTextChanged, this, [this, side] {
    StopTest(side);  // the test was of another spec
    Poll();
  });
}

void ConnectCamerasDialog::SetConnection(const LiveConnection& connection) {
  cameras_[0].spec->setCurrentText(connection.left);
  cameras_[1].spec->setCurrentText(connection.right);
  ui_->rig->setText(connection.rig_path);
  LoadRigSize();
}

LiveConnection ConnectCamerasDialog::connection() const {
  return {cameras_[0].spec->currentText().trimmed(),
          cameras_[1].spec->currentText().trimmed(),
          ui_->rig->text().trimmed(),
          {}};
}

void ConnectCamerasDialog::Test(Side side) {
  Camera& camera = cameras_[static_cast<int>(side)];
  StopTest(side);
  pairing_->Reset();
  const QString spec = camera.spec->currentText().trimmed();
  try {
    camera.probe = std::make_unique<CameraProbe>(side, spec.toStdString(), pairing_);
    camera.info->setText(tr("Opening %1…").arg(spec.toHtmlEscaped()));
    camera.test->setText(tr("Stop test"));
  } catch (const std::exception& e) {  // a spec that does not parse
    camera.info->setText(Warning(QString::fromStdString(e.what())));
  }
}

void ConnectCamerasDialog::StopTest(Side side) {
  Camera& camera = cameras_[static_cast<int>(side)];
  if (!camera.probe) return;
  DisposeLater(std::move(camera.probe));  // waits for a read in progress: not here
  camera.image_size = cv::Size();
  camera.test->setText(tr("Test"));
  camera.preview->setPixmap(QPixmap());
  camera.preview->setText(tr("no image"));
  camera.info->clear();
}

void ConnectCamerasDialog::Poll() {
  bool streaming[2] = {false, false};
  for (Side side : {Side::kLeft, Side::kRight}) {
    Camera& camera = cameras_[static_cast<int>(side)];
    if (!camera.probe) continue;
    const CameraProbe::Snapshot now = camera.probe->snapshot();
    const CameraStatus& status = now.status;
    camera.image_size = now.image_size;
    if (!now.preview.empty()) {
      camera.preview->setPixmap(QPixmap::fromImage(MatToQImage(now.preview)));
    }
    streaming[static_cast<int>(side)] = status.state == CameraState::kStreaming;
    switch (status.state) {
      case CameraState::kStreaming:
        camera.info->setText(tr("Streaming: %1 at %2 fps")
                                 .arg(now.image_size.empty() ? tr("–") : Size(now.image_size))
                                 .arg(status.fps, 0, 'f', 1));
        break;
      case CameraState::kLost:
        camera.info->setText(Warning(tr("Not streaming: %1 — trying again in %2 s")
                                         .arg(QString::fromStdString(status.error))
                                         .arg(std::ceil(status.retry_in_s), 0, 'f', 0)));
        break;
      case CameraState::kConnecting:
        camera.info->setText(
            tr("Opening %1…").arg(QString::fromStdString(camera.probe->spec()).toHtmlEscaped()));
        break;
      case CameraState::kStopped:
        camera.info->setText(tr("Stopped"));
        break;
    }
  }
  const PairingStats pairing = pairing_->stats();
  if (streaming[0] && streaming[1] && pairing.pairs >= kMinPairsForOffset) {
    ui_->offset->setText(tr("right − left %1 ms ± %2 ms (%3 pairs, %4 + %5 unpaired)")
                             .arg(pairing.offset_s * 1000.0, 0, 'f', 1)
                             .arg(pairing.offset_spread_s * 1000.0, 0, 'f', 1)
                             .arg(pairing.pairs)
                             .arg(pairing.unpaired[0])
                             .arg(pairing.unpaired[1]));
  } else {
    ui_->offset->setText(tr("– (measured while both cameras are tested)"));
  }
  UpdateChecks();
}

void ConnectCamerasDialog::LoadRigSize() {
  rig_size_ = cv::Size();
  rig_error_.clear();
  const QString path = ui_->rig->text().trimmed();
  if (path.isEmpty()) {
    ui_->rig_info->setText(
        tr("Choose the rig file (calibration.yaml) these cameras are calibrated by."));
  } else {
    try {
      // A few lines of YAML: read here, it takes no time worth a thread.
      const Intrinsics k = LoadRig(path.toStdString()).camera(Side::kLeft).intrinsics;
      rig_size_ = cv::Size(k.width_px, k.height_px);
      ui_->rig_info->setText(tr("Calibrated for %1 images").arg(Size(rig_size_)));
    } catch (const std::exception& e) {
      rig_error_ = QString::fromStdString(e.what());
      ui_->rig_info->setText(Warning(rig_error_));
    }
  }
  UpdateChecks();
}

void ConnectCamerasDialog::UpdateChecks() {
  QStringList problems;
  const QString rig_name = QFileInfo(ui_->rig->text().trimmed()).fileName();
  for (Side side : {Side::kLeft, Side::kRight}) {
    const cv::Size size = cameras_[static_cast<int>(side)].image_size;
    if (size.empty() || rig_size_.empty() || size == rig_size_) continue;
    problems << tr("The %1 camera gives %2 images, but %3 is calibrated for %4: choose the rig "
                   "of these cameras, or set the camera to %4.")
                    .arg(SideTitle(side), Size(size), rig_name, Size(rig_size_));
  }
  const cv::Size left = cameras_[0].image_size, right = cameras_[1].image_size;
  if (!left.empty() && !right.empty() && left != right) {
    problems << tr("The cameras' images differ in size: left %1, right %2.")
                    .arg(Size(left), Size(right));
  }
  ui_->message->setText(problems.isEmpty() ? QString() : Warning(problems.join(QLatin1Char(' '))));
  const LiveConnection c = connection();
  connect_->setEnabled(problems.isEmpty() && !c.left.isEmpty() && !c.right.isEmpty() &&
                       !rig_size_.empty());
}

void ConnectCamerasDialog::ChooseRig() {
  const QString start =
      ui_->rig->text().isEmpty() ? QDir::homePath() : QFileInfo(ui_->rig->text()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Rig calibration of these cameras"),
                                                    start, tr("Rig files (*.yaml *.yml)"));
  if (!path.isEmpty()) ui_->rig->setText(path);
}

void ConnectCamerasDialog::OnConnect() {
  const LiveConnection c = connection();
  // The tests let go of the cameras first: a V4L2 device opens once at a time.
  for (Side side : {Side::kLeft, Side::kRight}) StopTest(side);
  QSettings settings;
  settings.setValue(settings::kLiveLeftSpec, c.left);
  settings.setValue(settings::kLiveRightSpec, c.right);
  settings.setValue(settings::kLiveRig, c.rig_path);
  QStringList recent = settings.value(settings::kRecentCameraSpecs).toStringList();
  for (const QString& spec : {c.right, c.left}) {
    recent.removeAll(spec);
    recent.prepend(spec);
  }
  settings.setValue(settings::kRecentCameraSpecs,
                    QStringList(recent.mid(0, settings::kRecentCameraSpecsMax)));
  emit ConnectRequested(c);
  accept();
}

QString ConnectCamerasDialog::test_text(Side side) const {
  return cameras_[static_cast<int>(side)].info->text();
}

QString ConnectCamerasDialog::offset_text() const { return ui_->offset->text(); }

QString ConnectCamerasDialog::message() const { return ui_->message->text(); }

bool ConnectCamerasDialog::can_connect() const { return connect_->isEnabled(); }

}  // namespace lookout::gui
