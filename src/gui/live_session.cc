#include "gui/live_session.h"

#include "core/geometry/rig_io.h"
#include "core/pipeline/bridge_link.h"
#include "core/pipeline/frame_analyzer.h"
#include "core/pipeline/nav_feed.h"
#include "core/pipeline/recording_analyzer.h"
#include "core/util/check.h"

#include <deque>
#include <exception>
#include <utility>

#include <QDate>
#include <QDir>
#include <QStandardPaths>

namespace lookout::gui {
namespace {

// Long enough for a stop to be noticed at once, short enough not to spin.
constexpr std::chrono::milliseconds kNextTimeout(100);
// A camera of the wrong size fails every frame: say so once per this long.
constexpr std::chrono::seconds kErrorRepeat(10);

// Frame periods the nominal rate is the median of: enough that a camera's reconnection gap
// among them does not move it (the pairer forgets its periods at each loss).
constexpr size_t kRecentPeriods = 50;
constexpr size_t kMinPeriods = 5;

// The rate a new recording declares: the median period between the frames taken lately, else
// the cameras' frame counts over their last seconds, else the recording format's default.
double NominalFps(const std::deque<double>& periods, const LiveStatus& status) {
  if (periods.size() >= kMinPeriods) return 1.0 / Median(periods);
  for (const CameraStatus& camera : status.cameras) {
    if (camera.fps > 0.0) return camera.fps;
  }
  return RecordingInfo{}.fps;
}

}  // namespace

LiveSession::LiveSession(const LiveConnection& connection, AnalyzerFactory factory, QObject* parent)
    : AnalysisSession(parent), connection_(connection), factory_(std::move(factory)) {
  qRegisterMetaType<LiveSummary>();
  if (!factory_) {
    factory_ = [](const std::string& rig, std::shared_ptr<const NavFeed> nav) {
      return MakeLiveAnalyzer(rig, OwnShipSetup{}, std::move(nav));
    };
  }
  SetErrorRepeatInterval(kErrorRepeat);
  SetAlertLogDir(QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                     .filePath(QStringLiteral("alerts")));
}

void LiveSession::SetAlertLogDir(const QString& dir) {
  alert_log_dir_ = dir;
  alert_log_ = std::make_unique<LiveAlertLog>(QDir::toNativeSeparators(dir).toStdString());
}

void LiveSession::OnResult(const FrameResult& result) {
  const std::optional<RecorderStatus> recording = recording_.status();
  const std::string dir = recording && recording->recording ? recording->dir : std::string();
  const std::string error = alert_log_->Log(result, dir, QDate::currentDate());
  if (!error.empty()) emit ErrorOccurred(tr("Alert log: %1").arg(QString::fromStdString(error)));
}

LiveSession::~LiveSession() { StopAndJoin(); }

QString LiveSession::label() const {
  return tr("live cameras %1 | %2").arg(connection_.left, connection_.right);
}

void LiveSession::SourceMain() {
  const std::string rig_path = connection_.rig_path.toStdString();
  LiveOptions options;
  options.left = connection_.left.toStdString();
  options.right = connection_.right.toStdString();
  std::unique_ptr<FrameAnalyzer> analyzer;
  std::unique_ptr<LiveStereoSource> source;
  std::unique_ptr<BridgeInputs> nav_inputs;
  LiveSummary summary;
  summary.connection = connection_;
  QDateTime epoch_wall;
  try {
    LOOKOUT_CHECK(!rig_path.empty()) << "no rig file (calibration.yaml) given for the cameras";
    const Intrinsics rig_camera = LoadRig(rig_path).camera(Side::kLeft).intrinsics;
    summary.width_px = rig_camera.width_px;
    summary.height_px = rig_camera.height_px;
    std::shared_ptr<NavFeed> feed;
    if (!connection_.nav_inputs.isEmpty()) {
      std::vector<std::string> urls;
      for (const QString& url : connection_.nav_inputs) urls.push_back(url.trimmed().toStdString());
      feed = std::make_shared<NavFeed>();
      nav_inputs = std::make_unique<BridgeInputs>(urls, feed);
      nav_inputs->SetRecorder(
          [this](double time_s, const std::string& line) { recording_.SubmitNav(time_s, line); });
    }
    analyzer = factory_(rig_path, feed);
    recording_.SetRig(options.left, options.right, rig_path);
    epoch_wall = QDateTime::currentDateTime();
    source = std::make_unique<LiveStereoSource>(options);  // the cameras open on their threads
  } catch (const std::exception& e) {
    emit OpenFailed(tr("Cannot start the %1: %2").arg(label(), QString::fromStdString(e.what())));
    emit Finished();
    return;
  }
  LiveStereoSource* running = source.get();
  const bool begun = BeginAnalysis(std::move(analyzer), [&] {
    source_ = std::move(source);
    nav_inputs_ = std::move(nav_inputs);
    epoch_wall_ = epoch_wall;
  });
  if (!begun) {
    emit Finished();  // `source` stops its cameras here, on this thread
    return;
  }
  emit Opened(summary);
  RunAnalysis([this, running] { Pump(running); });

  // The cameras' and the recorder's threads end here, so no join ever reaches the GUI thread.
  std::unique_ptr<LiveStereoSource> ending;
  std::unique_ptr<BridgeInputs> ending_nav;
  {
    std::lock_guard<std::mutex> lock(mutex());
    ending.swap(source_);
    ending_nav.swap(nav_inputs_);
  }
  ending_nav.reset();  // joins the inputs' threads before the recording closes
  ending->Stop();
  recording_.Close();
  ending.reset();
  emit Finished();
}

void LiveSession::Pump(LiveStereoSource* source) {
  bool first = true;
  std::deque<double> periods;
  double last_time_s = -1.0;
  while (!stop_requested()) {
    StereoFrame frame;
    if (!source->NextFor(&frame, kNextTimeout)) continue;
    const double time_s = frame.left.empty() ? frame.right_time_s : frame.left_time_s;
    if (last_time_s >= 0.0 && time_s > last_time_s) periods.push_back(time_s - last_time_s);
    if (periods.size() > kRecentPeriods) periods.pop_front();
    last_time_s = time_s;
    recording_.Feed(frame, [&] { return NominalFps(periods, source->status()); });
    ApplyCentralCommands();
    PlaybackFrame taken;
    taken.frame = std::move(frame);
    taken.restart = std::exchange(first, false);
    taken.read_at = std::chrono::steady_clock::now();
    if (!slot().Put(std::move(taken))) return;  // closed: stopping
  }
}

// Acknowledgements and silences from a central alert display (ACN on a navigation input).
void LiveSession::ApplyCentralCommands() {
  std::vector<AlertCommand> commands;
  {
    std::lock_guard<std::mutex> lock(mutex());
    if (nav_inputs_) commands = nav_inputs_->TakeCommands();
  }
  for (const AlertCommand& command : commands) ApplyAlertCommand(command);
}

QString LiveSession::nav_status() const {
  std::lock_guard<std::mutex> lock(mutex());
  return nav_inputs_ ? QString::fromStdString(nav_inputs_->StatusLine()) : QString();
}

std::optional<LiveStatus> LiveSession::status() const {
  std::lock_guard<std::mutex> lock(mutex());
  if (!source_) return std::nullopt;
  return source_->status();
}

QDateTime LiveSession::WallTime(double live_s) const {
  std::lock_guard<std::mutex> lock(mutex());
  return epoch_wall_.addMSecs(static_cast<qint64>(live_s * 1000.0));
}

void LiveSession::StartRecording(const QString& dir) { recording_.Start(dir.toStdString()); }

void LiveSession::StopRecording() { recording_.Stop(); }

}  // namespace lookout::gui
