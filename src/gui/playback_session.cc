#include "gui/playback_session.h"

#include "core/io/recording.h"
#include "core/io/recording_source.h"
#include "core/pipeline/frame_processor.h"
#include "core/pipeline/processing_loop.h"
#include "gui/image_convert.h"
#include "gui/overlay_geometry.h"

#include <exception>
#include <string>
#include <utility>

namespace lookout::gui {
namespace {

RecordingSummary Summarize(const QString& dir, const RecordingReader& reader) {
  RecordingSummary summary;
  summary.dir = dir;
  summary.source = QString::fromStdString(reader.info().source);
  summary.frame_count = reader.frame_count();
  summary.fps = reader.info().fps;
  summary.width_px = reader.info().width_px;
  summary.height_px = reader.info().height_px;
  for (const std::string& warning : reader.warnings()) {
    summary.warnings << QString::fromStdString(warning);
  }
  return summary;
}

}  // namespace

PlaybackSession::PlaybackSession(const QString& dir, ProcessorFactory factory, QObject* parent)
    : QObject(parent), dir_(dir), factory_(std::move(factory)) {
  qRegisterMetaType<RecordingSummary>();
  qRegisterMetaType<std::shared_ptr<const DisplayFrame>>();
}

PlaybackSession::~PlaybackSession() {
  RequestStop();
  if (playback_thread_.joinable()) playback_thread_.join();
}

void PlaybackSession::Start() {
  if (playback_thread_.joinable()) return;
  playback_thread_ = std::thread([this] { PlaybackThreadMain(); });
}

void PlaybackSession::RequestStop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_requested_ = true;
  stop_ = true;
  if (playback_) playback_->Stop();
  slot_.Close();  // wakes a playback blocked on a full slot and the processing loop
}

void PlaybackSession::PlaybackThreadMain() {
  std::unique_ptr<RecordingSource> source;
  std::unique_ptr<FrameProcessor> processor;
  try {
    source = std::make_unique<RecordingSource>(dir_.toStdString());
    processor = factory_(source->reader());
  } catch (const std::exception& e) {
    emit OpenFailed(
        tr("Cannot open the recording %1: %2").arg(dir_, QString::fromStdString(e.what())));
    emit Finished();
    return;
  }
  const RecordingSummary summary = Summarize(dir_, source->reader());
  rectification_ = processor->rectification();

  PlaybackEvents events;
  events.playing_changed = [this](bool playing) { emit PlayingChanged(playing); };
  events.end_reached = [this] { emit EndReached(); };
  events.error = [this](const std::string& message) {
    emit ErrorOccurred(tr("%1: %2").arg(dir_, QString::fromStdString(message)));
  };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_requested_) {
      emit Finished();
      return;
    }
    playback_ = std::make_unique<PacedPlayback>(std::move(source), std::move(events));
    playback_->SetPaced(paced_);
    playback_->SetLoop(loop_playback_);
    playback_->SetRate(rate_);
    processor_ = processor.get();
    processor_->SetOptions(options_);
    loop_ = std::make_unique<ProcessingLoop>(std::move(processor), &slot_);
  }
  emit Opened(summary);

  std::thread processing([this] {
    loop_->Run(
        [this] { return stop_.load(); },
        [this](PlaybackFrame&& frame, FrameResult&& result) {
          Deliver(std::move(frame), std::move(result));
        },
        [this](const std::string& message) {
          emit ErrorOccurred(tr("Processing %1: %2").arg(dir_, QString::fromStdString(message)));
        });
  });
  playback_->Run([this](PlaybackFrame&& frame) {
    return paced_ ? slot_.Put(std::move(frame)) : slot_.PutWhenEmpty(std::move(frame));
  });
  // Shutdown order (GUIDE §3): the source has stopped; close the slot so the consumer
  // wakes, join it, then let the owner destroy.
  stop_ = true;
  slot_.Close();
  processing.join();
  emit Finished();
}

void PlaybackSession::Deliver(PlaybackFrame&& frame, FrameResult&& result) {
  // Conversion and overlay mapping happen here, on the processing thread: the GUI only paints.
  auto display = std::make_shared<DisplayFrame>();
  display->index = frame.frame.index;
  display->time_s = frame.frame.left_time_s;
  display->left = MatToQImage(frame.frame.left);
  display->right = MatToQImage(frame.frame.right);
  display->overlay = MakeOverlayGeometry(result, rectification_);
  display->result = std::make_shared<const FrameResult>(std::move(result));
  display->read_at = frame.read_at;
  display->dropped_frames = slot_.dropped();
  emit FrameReady(std::move(display));
}

void PlaybackSession::WithPlayback(const std::function<void(PacedPlayback&)>& control) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (playback_) control(*playback_);
}

void PlaybackSession::PostCommand(std::function<void(FrameProcessor&)> command) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (loop_) loop_->Post(std::move(command));
}

void PlaybackSession::Play() {
  WithPlayback([](PacedPlayback& p) { p.Play(); });
}

void PlaybackSession::Pause() {
  WithPlayback([](PacedPlayback& p) { p.Pause(); });
}

void PlaybackSession::Step(int delta) {
  WithPlayback([delta](PacedPlayback& p) { p.Step(delta); });
}

void PlaybackSession::Seek(qint64 index) {
  WithPlayback([index](PacedPlayback& p) { p.Seek(index); });
}

void PlaybackSession::SetRate(double rate) {
  rate_ = rate;
  WithPlayback([rate](PacedPlayback& p) { p.SetRate(rate); });
}

void PlaybackSession::SetLoop(bool loop) {
  loop_playback_ = loop;
  WithPlayback([loop](PacedPlayback& p) { p.SetLoop(loop); });
}

void PlaybackSession::SetPaced(bool paced) {
  paced_ = paced;
  WithPlayback([paced](PacedPlayback& p) { p.SetPaced(paced); });
}

void PlaybackSession::PauseAfter(qint64 index) {
  WithPlayback([index](PacedPlayback& p) { p.PauseAfter(index); });
}

void PlaybackSession::AcquireTarget(const QPointF& left_px) {
  PostCommand([this, left_px](FrameProcessor& processor) {
    const int id = processor.AcquireManualTarget(Eigen::Vector2d(left_px.x(), left_px.y()));
    emit TargetAcquired(id, left_px);
  });
}

void PlaybackSession::CancelTarget(int id) {
  PostCommand([id](FrameProcessor& processor) { processor.CancelTarget(id); });
}

void PlaybackSession::SetOptions(std::shared_ptr<const PipelineOptions> options) {
  if (!options) return;
  std::lock_guard<std::mutex> lock(mutex_);
  options_ = options;
  if (processor_) processor_->SetOptions(std::move(options));
}

void PlaybackSession::CancelAllTargets() {
  PostCommand([](FrameProcessor& processor) { processor.CancelAllTargets(); });
}

}  // namespace lookout::gui
