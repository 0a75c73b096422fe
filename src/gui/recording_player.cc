#include "gui/recording_player.h"

#include "core/io/recording.h"
#include "core/io/stereo_frame.h"
#include "gui/image_convert.h"

#include <QTimer>
#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

namespace lookout::gui {

std::shared_ptr<const DisplayFrame> MakeDisplayFrame(const StereoFrame& frame, qint64 index) {
  auto display = std::make_shared<DisplayFrame>();
  display->index = index;
  display->time_s = frame.left_time_s;
  display->left = MatToQImage(frame.left);
  display->right = MatToQImage(frame.right);
  return display;
}

RecordingPlayer::RecordingPlayer(QObject* parent) : QObject(parent), timer_(new QTimer(this)) {
  qRegisterMetaType<RecordingSummary>();
  qRegisterMetaType<std::shared_ptr<const DisplayFrame>>();
  // A child timer moves to the worker thread together with its parent.
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &RecordingPlayer::OnTick);
}

RecordingPlayer::~RecordingPlayer() = default;

void RecordingPlayer::RequestSeek(qint64 index) {
  pending_seek_.store(index);
  if (!seek_posted_.exchange(true)) {
    QMetaObject::invokeMethod(this, &RecordingPlayer::ProcessSeek, Qt::QueuedConnection);
  }
}

void RecordingPlayer::Open(const QString& dir) {
  SetPlaying(false);
  std::unique_ptr<RecordingReader> reader;
  try {
    reader = std::make_unique<RecordingReader>(dir.toStdString());
  } catch (const std::exception& e) {
    // The previous recording, if any, stays open and usable.
    emit ErrorOccurred(
        tr("Cannot open the recording %1: %2").arg(dir, QString::fromStdString(e.what())));
    return;
  }
  reader_ = std::move(reader);
  const RecordingInfo& info = reader_->info();
  summary_ = RecordingSummary{};
  summary_.dir = dir;
  summary_.source = QString::fromStdString(info.source);
  summary_.frame_count = reader_->frame_count();
  summary_.fps = info.fps;
  summary_.width_px = info.width_px;
  summary_.height_px = info.height_px;
  for (const std::string& warning : reader_->warnings()) {
    summary_.warnings << QString::fromStdString(warning);
  }
  current_index_ = -1;
  emit Opened(summary_);
  if (summary_.frame_count > 0) EmitNext();
}

void RecordingPlayer::CloseRecording() {
  SetPlaying(false);
  reader_.reset();
  summary_ = RecordingSummary{};
  current_index_ = -1;
}

void RecordingPlayer::Play() {
  if (!reader_ || summary_.frame_count <= 0) return;
  // Playing at the end starts over.
  if (current_index_ >= summary_.frame_count - 1 && !EmitAt(0)) return;
  SetPlaying(true);
}

void RecordingPlayer::Pause() { SetPlaying(false); }

void RecordingPlayer::Step(int delta) {
  SetPlaying(false);
  if (!reader_ || delta == 0) return;
  if (delta == 1) {
    EmitNext();
  } else {
    const qint64 target = std::clamp<qint64>(current_index_ + delta, 0, summary_.frame_count - 1);
    if (target != current_index_) EmitAt(target);
  }
}

void RecordingPlayer::SetFastMode(bool fast) {
  fast_ = fast;
  UpdateTimer();
}

void RecordingPlayer::FrameConsumed() {
  in_flight_ = std::max(0, in_flight_ - 1);
  if (playing_ && fast_ && in_flight_ == 0) EmitNext();
}

void RecordingPlayer::OnTick() {
  if (!playing_ || in_flight_ > 0) return;  // the GUI is behind: skip this tick
  EmitNext();
}

void RecordingPlayer::ProcessSeek() {
  seek_posted_.store(false);
  const qint64 index = pending_seek_.exchange(-1);
  if (!reader_ || index < 0 || index >= summary_.frame_count || index == current_index_) return;
  EmitAt(index);
}

bool RecordingPlayer::EmitNext() {
  if (!reader_) return false;
  StereoFrame frame;
  try {
    if (!reader_->ReadNext(&frame)) {
      SetPlaying(false);
      emit EndReached();
      return false;
    }
  } catch (const std::exception& e) {
    SetPlaying(false);
    emit ErrorOccurred(tr("Cannot read frame %1 of %2: %3")
                           .arg(current_index_ + 1)
                           .arg(summary_.dir, QString::fromStdString(e.what())));
    return false;
  }
  Emit(frame, current_index_ + 1);
  return true;
}

bool RecordingPlayer::EmitAt(qint64 index) {
  if (!reader_) return false;
  try {
    Emit(reader_->Read(index), index);
  } catch (const std::exception& e) {
    SetPlaying(false);
    emit ErrorOccurred(tr("Cannot read frame %1 of %2: %3")
                           .arg(index)
                           .arg(summary_.dir, QString::fromStdString(e.what())));
    return false;
  }
  return true;
}

void RecordingPlayer::Emit(const StereoFrame& frame, qint64 expected_index) {
  // The reader numbers frames; trust it, and fall back on our own count if it did not.
  current_index_ = frame.index >= 0 ? frame.index : expected_index;
  ++in_flight_;
  emit FrameReady(MakeDisplayFrame(frame, current_index_));
}

void RecordingPlayer::SetPlaying(bool playing) {
  if (playing == playing_) return;
  playing_ = playing;
  UpdateTimer();
  emit PlayingChanged(playing_);
  if (playing_ && fast_ && in_flight_ == 0) EmitNext();
}

void RecordingPlayer::UpdateTimer() {
  if (!playing_ || fast_) {
    timer_->stop();
    return;
  }
  const double fps = summary_.fps > 0.0 ? summary_.fps : 10.0;
  timer_->start(std::max(1, static_cast<int>(std::lround(1000.0 / fps))));
}

}  // namespace lookout::gui
