#include "gui/playback_session.h"

#include "core/io/recording.h"
#include "core/io/recording_source.h"
#include "core/pipeline/frame_analyzer.h"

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

PlaybackSession::PlaybackSession(const QString& dir, AnalyzerFactory factory, QObject* parent)
    : AnalysisSession(parent), dir_(dir), factory_(std::move(factory)) {
  qRegisterMetaType<RecordingSummary>();
}

PlaybackSession::~PlaybackSession() { StopAndJoin(); }

void PlaybackSession::StopSource() {
  if (playback_) playback_->Stop();
}

void PlaybackSession::SourceMain() {
  std::unique_ptr<RecordingSource> source;
  std::unique_ptr<FrameAnalyzer> analyzer;
  try {
    source = std::make_unique<RecordingSource>(dir_.toStdString());
    analyzer = factory_(source->reader());
  } catch (const std::exception& e) {
    emit OpenFailed(
        tr("Cannot open the recording %1: %2").arg(dir_, QString::fromStdString(e.what())));
    emit Finished();
    return;
  }
  const RecordingSummary summary = Summarize(dir_, source->reader());

  PlaybackEvents events;
  events.playing_changed = [this](bool playing) { emit PlayingChanged(playing); };
  events.end_reached = [this] { emit EndReached(); };
  events.error = [this](const std::string& message) {
    emit ErrorOccurred(tr("%1: %2").arg(dir_, QString::fromStdString(message)));
  };
  auto playback = std::make_unique<PacedPlayback>(std::move(source), std::move(events));
  PacedPlayback* running = playback.get();
  const bool begun = BeginAnalysis(std::move(analyzer), [&] {
    // Under the lock the controls take: none set meanwhile is lost.
    playback->SetPaced(paced_);
    playback->SetLoop(loop_playback_);
    playback->SetRate(rate_);
    playback_ = std::move(playback);
  });
  if (!begun) {
    emit Finished();
    return;
  }
  emit Opened(summary);
  RunAnalysis([this, running] {
    running->Run([this](PlaybackFrame&& frame) {
      return paced_ ? slot().Put(std::move(frame)) : slot().PutWhenEmpty(std::move(frame));
    });
  });
  emit Finished();
}

void PlaybackSession::WithPlayback(const std::function<void(PacedPlayback&)>& control) {
  std::lock_guard<std::mutex> lock(mutex());
  if (playback_) control(*playback_);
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

}  // namespace lookout::gui
