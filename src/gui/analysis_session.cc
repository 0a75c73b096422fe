#include "gui/analysis_session.h"

#include "core/pipeline/analysis_loop.h"
#include "core/pipeline/bridge_link.h"
#include "core/pipeline/frame_analyzer.h"
#include "gui/image_convert.h"
#include "gui/overlay_geometry.h"

#include <optional>
#include <utility>

namespace lookout::gui {

AnalysisSession::AnalysisSession(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const DisplayFrame>>();
  qRegisterMetaType<std::shared_ptr<const AlertSnapshot>>();
}

AnalysisSession::~AnalysisSession() = default;

void AnalysisSession::Start() {
  if (source_thread_.joinable()) return;
  source_thread_ = std::thread([this] { SourceMain(); });
}

void AnalysisSession::StopAndJoin() {
  RequestStop();
  if (source_thread_.joinable()) source_thread_.join();
}

void AnalysisSession::RequestStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_ = true;
  StopSource();
  slot_.Close();  // wakes a source blocked on a full slot and the processing loop
}

bool AnalysisSession::BeginAnalysis(std::unique_ptr<FrameAnalyzer> analyzer,
                                    const std::function<void()>& publish) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stop_) return false;
  rectification_ = analyzer->rectification();
  analyzer_ = analyzer.get();
  analyzer_->SetOptions(options_);
  loop_ = std::make_unique<AnalysisLoop>(std::move(analyzer), &slot_);
  publish();
  return true;
}

void AnalysisSession::RunAnalysis(const std::function<void()>& produce) {
  std::thread processing([this] {
    loop_->Run([this] { return stop_.load(); },
               [this](PlaybackFrame&& frame, FrameResult&& result) {
                 Deliver(std::move(frame), std::move(result));
               },
               [this](const std::string& message) { ReportAnalysisError(message); });
  });
  produce();
  stop_ = true;
  slot_.Close();
  processing.join();
}

void AnalysisSession::Deliver(PlaybackFrame&& frame, FrameResult&& result) {
  failing_ = false;
  OnResult(result);
  std::shared_ptr<BridgeOutput> nmea;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    nmea = nmea_output_;
  }
  if (nmea) {
    std::lock_guard<std::mutex> lock(nmea_mutex_);
    nmea->Send(result);
  }
  // Conversion and overlay mapping happen here, on the processing thread: the GUI only paints.
  auto display = std::make_shared<DisplayFrame>();
  display->index = frame.frame.index;
  display->time_s = frame.frame.left.empty() ? frame.frame.right_time_s : frame.frame.left_time_s;
  display->left = MatToQImage(frame.frame.left);  // null while that camera is lost
  display->right = MatToQImage(frame.frame.right);
  display->overlay = MakeOverlayGeometry(result, rectification_);
  display->result = std::make_shared<const FrameResult>(std::move(result));
  display->read_at = frame.read_at;
  display->dropped_frames = slot_.dropped();
  emit FrameReady(std::move(display));
}

void AnalysisSession::ReportAnalysisError(const std::string& message) {
  const auto now = std::chrono::steady_clock::now();
  const bool repeat = failing_ && now - last_error_at_ < error_repeat_;
  failing_ = true;
  if (repeat) return;
  last_error_at_ = now;
  emit ErrorOccurred(tr("Processing %1: %2").arg(label(), QString::fromStdString(message)));
}

void AnalysisSession::PostCommand(std::function<void(FrameAnalyzer&)> command) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (loop_) loop_->Post(std::move(command));
}

void AnalysisSession::AcquireTarget(const QPointF& left_px) {
  PostCommand([this, left_px](FrameAnalyzer& analyzer) {
    const int id = analyzer.AcquireManualTarget(Eigen::Vector2d(left_px.x(), left_px.y()));
    emit TargetAcquired(id, left_px);
  });
}

void AnalysisSession::CancelTarget(int id) {
  PostCommand([id](FrameAnalyzer& analyzer) { analyzer.CancelTarget(id); });
}

void AnalysisSession::CancelAllTargets() {
  PostCommand([](FrameAnalyzer& analyzer) { analyzer.CancelAllTargets(); });
}

void AnalysisSession::ApplyAlertCommand(const AlertCommand& command) {
  PostCommand([this, command](FrameAnalyzer& analyzer) {
    analyzer.ApplyAlertCommand(command);
    if (const std::optional<AlertSnapshot> alerts = analyzer.CurrentAlerts()) {
      emit AlertsChanged(std::make_shared<const AlertSnapshot>(*alerts));
    }
  });
}

void AnalysisSession::SetOptions(std::shared_ptr<const PipelineOptions> options) {
  if (!options) return;
  std::lock_guard<std::mutex> lock(mutex_);
  options_ = options;
  if (analyzer_) analyzer_->SetOptions(std::move(options));
}

QString AnalysisSession::SetNmeaOutput(const QString& destination) {
  std::shared_ptr<BridgeOutput> output;
  QString error;
  if (!destination.trimmed().isEmpty()) {
    try {
      output = std::make_shared<BridgeOutput>(destination.trimmed().toStdString());
    } catch (const std::exception& e) {
      error = tr("NMEA output %1: %2").arg(destination, QString::fromStdString(e.what()));
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  nmea_output_ = std::move(output);
  return error;
}

QString AnalysisSession::nmea_output_summary() const {
  std::shared_ptr<BridgeOutput> output;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    output = nmea_output_;
  }
  if (!output) return {};
  std::lock_guard<std::mutex> lock(nmea_mutex_);
  return QString::fromStdString(output->Summary());
}

}  // namespace lookout::gui
