#include "gui/connect_cameras_dialog.h"

#include "core/geometry/rig_io.h"
#include "gui/camera_probe.h"
#include "gui/display_colors.h"
#include "gui/dispose_later.h"
#include "gui/image_convert.h"
#include "gui/settings.h"

#include <cmath>
#include <exception>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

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

QString SpecHelp() {
  return QObject::tr(
      "<b>Sources</b>: <tt>v4l2:///dev/video0</tt> a USB camera (add "
      "<tt>?width=1920&amp;height=1080&amp;fps=10</tt> to choose its mode) · "
      "<tt>rtsp://host:554/stream</tt> an IP camera · <tt>gst:PIPELINE</tt> any GStreamer "
      "pipeline · <tt>file:/path/left.mkv</tt> a video file, played at its frame rate as if "
      "it were a camera · <tt>http://</tt>, <tt>udp://</tt>, <tt>rtmp://</tt> or "
      "<tt>ffmpeg:URL</tt> anything FFmpeg opens.");
}

}  // namespace

ConnectCamerasDialog::ConnectCamerasDialog(QWidget* parent)
    : QDialog(parent), pairing_(std::make_shared<ProbePairing>()) {
  qRegisterMetaType<LiveConnection>();
  setWindowTitle(tr("Connect cameras"));
  auto* layout = new QVBoxLayout(this);
  auto* cameras = new QHBoxLayout;
  cameras->addWidget(MakeCameraBox(Side::kLeft));
  cameras->addWidget(MakeCameraBox(Side::kRight));
  layout->addLayout(cameras);
  auto* help = new QLabel(SpecHelp(), this);
  help->setWordWrap(true);
  help->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(help);

  auto* form = new QFormLayout;
  offset_ = new QLabel(this);
  offset_->setObjectName(QStringLiteral("offset"));
  form->addRow(tr("Offset:"), offset_);
  auto* rig_row = new QHBoxLayout;
  rig_ = new QLineEdit(this);
  rig_->setPlaceholderText(tr("calibration.yaml of these cameras"));
  auto* browse = new QPushButton(tr("Browse…"), this);
  rig_row->addWidget(rig_, 1);
  rig_row->addWidget(browse);
  form->addRow(tr("Rig:"), rig_row);
  rig_info_ = new QLabel(this);
  form->addRow(QString(), rig_info_);
  layout->addLayout(form);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  layout->addWidget(message_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  connect_ = buttons->addButton(tr("Connect"), QDialogButtonBox::AcceptRole);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(connect_, &QPushButton::clicked, this, &ConnectCamerasDialog::OnConnect);
  connect(browse, &QPushButton::clicked, this, &ConnectCamerasDialog::ChooseRig);
  connect(rig_, &QLineEdit::textChanged, this, [this] { LoadRigSize(); });

  QSettings settings;
  SetConnection({settings.value(settings::kLiveLeftSpec).toString(),
                 settings.value(settings::kLiveRightSpec).toString(),
                 settings.value(settings::kLiveRig).toString()});
  connect(&poll_, &QTimer::timeout, this, &ConnectCamerasDialog::Poll);
  poll_.start(kPollMs);
  Poll();
}

ConnectCamerasDialog::~ConnectCamerasDialog() {
  for (Side side : {Side::kLeft, Side::kRight}) StopTest(side);
}

QWidget* ConnectCamerasDialog::MakeCameraBox(Side side) {
  Camera& camera = cameras_[static_cast<int>(side)];
  auto* box = new QGroupBox(side == Side::kLeft ? tr("Left camera") : tr("Right camera"), this);
  auto* grid = new QGridLayout(box);
  camera.spec = new QComboBox(box);
  camera.spec->setEditable(true);
  camera.spec->setInsertPolicy(QComboBox::NoInsert);
  camera.spec->setMinimumWidth(320);
  camera.spec->addItems(QSettings().value(settings::kRecentCameraSpecs).toStringList());
  camera.spec->setCurrentText(QString());
  camera.test = new QPushButton(tr("Test"), box);
  camera.test->setToolTip(tr("Open this camera now and show what it gives"));
  camera.preview = new QLabel(tr("no image"), box);
  camera.preview->setFixedSize(CameraProbe::kPreviewSize.width, CameraProbe::kPreviewSize.height);
  camera.preview->setAlignment(Qt::AlignCenter);
  camera.preview->setFrameShape(QFrame::StyledPanel);
  camera.info = new QLabel(box);
  camera.info->setWordWrap(true);
  camera.info->setMinimumWidth(CameraProbe::kPreviewSize.width);
  camera.info->setObjectName(side == Side::kLeft ? QStringLiteral("left_test")
                                                 : QStringLiteral("right_test"));
  grid->addWidget(camera.spec, 0, 0);
  grid->addWidget(camera.test, 0, 1);
  grid->addWidget(camera.preview, 1, 0, 1, 2, Qt::AlignHCenter);
  grid->addWidget(camera.info, 2, 0, 1, 2);
  connect(camera.test, &QPushButton::clicked, this, [this, side] {
    if (cameras_[static_cast<int>(side)].probe) {
      StopTest(side);
      Poll();
    } else {
      Test(side);
    }
  });
  connect(camera.spec, &QComboBox::currentTextChanged, this, [this, side] {
    StopTest(side);  // the test was of another spec
    Poll();
  });
  return box;
}

void ConnectCamerasDialog::SetConnection(const LiveConnection& connection) {
  cameras_[0].spec->setCurrentText(connection.left);
  cameras_[1].spec->setCurrentText(connection.right);
  rig_->setText(connection.rig_path);
  LoadRigSize();
}

LiveConnection ConnectCamerasDialog::connection() const {
  return {cameras_[0].spec->currentText().trimmed(), cameras_[1].spec->currentText().trimmed(),
          rig_->text().trimmed()};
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
    offset_->setText(tr("right − left %1 ms ± %2 ms (%3 pairs, %4 + %5 unpaired)")
                         .arg(pairing.offset_s * 1000.0, 0, 'f', 1)
                         .arg(pairing.offset_spread_s * 1000.0, 0, 'f', 1)
                         .arg(pairing.pairs)
                         .arg(pairing.unpaired[0])
                         .arg(pairing.unpaired[1]));
  } else {
    offset_->setText(tr("– (measured while both cameras are tested)"));
  }
  UpdateChecks();
}

void ConnectCamerasDialog::LoadRigSize() {
  rig_size_ = cv::Size();
  rig_error_.clear();
  const QString path = rig_->text().trimmed();
  if (path.isEmpty()) {
    rig_info_->setText(
        tr("Choose the rig file (calibration.yaml) these cameras are calibrated by."));
  } else {
    try {
      // A few lines of YAML: read here, it takes no time worth a thread.
      const Intrinsics k = LoadRig(path.toStdString()).camera(Side::kLeft).intrinsics;
      rig_size_ = cv::Size(k.width_px, k.height_px);
      rig_info_->setText(tr("Calibrated for %1 images").arg(Size(rig_size_)));
    } catch (const std::exception& e) {
      rig_error_ = QString::fromStdString(e.what());
      rig_info_->setText(Warning(rig_error_));
    }
  }
  UpdateChecks();
}

void ConnectCamerasDialog::UpdateChecks() {
  QStringList problems;
  const QString rig_name = QFileInfo(rig_->text().trimmed()).fileName();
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
  message_->setText(problems.isEmpty() ? QString() : Warning(problems.join(QLatin1Char(' '))));
  const LiveConnection c = connection();
  connect_->setEnabled(problems.isEmpty() && !c.left.isEmpty() && !c.right.isEmpty() &&
                       !rig_size_.empty());
}

void ConnectCamerasDialog::ChooseRig() {
  const QString start =
      rig_->text().isEmpty() ? QDir::homePath() : QFileInfo(rig_->text()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Rig calibration of these cameras"),
                                                    start, tr("Rig files (*.yaml *.yml)"));
  if (!path.isEmpty()) rig_->setText(path);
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

QString ConnectCamerasDialog::offset_text() const { return offset_->text(); }

QString ConnectCamerasDialog::message() const { return message_->text(); }

bool ConnectCamerasDialog::can_connect() const { return connect_->isEnabled(); }

}  // namespace lookout::gui
