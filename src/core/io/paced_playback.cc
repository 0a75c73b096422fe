#include "core/io/paced_playback.h"

#include <algorithm>
#include <exception>
#include <utility>

namespace lookout {
namespace {

// Further behind the media clock than this (a slow disk, a rate the decoder cannot keep up
// with), playback restarts the clock at the late frame instead of rushing to catch up.
constexpr std::chrono::milliseconds kMaxLag(500);

}  // namespace

PacedPlayback::PacedPlayback(std::unique_ptr<FrameSource> source, PlaybackEvents events)
    : source_(std::move(source)), events_(std::move(events)) {
  frame_count_ = source_->FrameCount();
}

PacedPlayback::~PacedPlayback() = default;

void PacedPlayback::Play() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    playing_ = true;
    reanchor_ = true;
    if (frame_count_ > 0 && current_index_ >= frame_count_ - 1 && seek_ < 0) seek_ = 0;
  }
  changed_.notify_all();
}

void PacedPlayback::Pause() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    playing_ = false;
  }
  changed_.notify_all();
}

void PacedPlayback::Step(int delta) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    step_ += delta;
  }
  changed_.notify_all();
}

void PacedPlayback::Seek(int64_t index) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frame_count_ == 0) return;
    seek_ = frame_count_ > 0 ? std::clamp<int64_t>(index, 0, frame_count_ - 1)
                             : std::max<int64_t>(index, 0);
  }
  changed_.notify_all();
}

void PacedPlayback::SetRate(double rate) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    rate_ = std::clamp(rate, kMinRate, kMaxRate);
    reanchor_ = true;
  }
  changed_.notify_all();
}

void PacedPlayback::SetLoop(bool loop) {
  std::lock_guard<std::mutex> lock(mutex_);
  loop_ = loop;
}

void PacedPlayback::SetPaced(bool paced) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paced_ = paced;
    reanchor_ = true;
  }
  changed_.notify_all();
}

void PacedPlayback::PauseAfter(int64_t index) {
  std::lock_guard<std::mutex> lock(mutex_);
  pause_after_ = index;
}

void PacedPlayback::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
}

void PacedPlayback::Run(const FrameSink& deliver) {
  deliver_ = &deliver;
  if (frame_count_ != 0 && !ReadAndDeliver(int64_t{0}, true)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (seek_ >= 0) {
      const int64_t index = seek_;
      seek_ = -1;
      pending_.reset();
      reanchor_ = true;
      lock.unlock();
      if (!ReadAndDeliver(index, true)) return;
      lock.lock();
      continue;
    }
    if (step_ != 0) {
      const int delta = step_;
      step_ = 0;
      playing_ = false;
      int64_t target = std::max<int64_t>(0, current_index_ + delta);
      if (frame_count_ > 0) target = std::min(target, frame_count_ - 1);
      std::optional<PlaybackFrame> next;
      next.swap(pending_);
      lock.unlock();
      ReportPlaying();
      bool ok = true;
      if (delta == 1) {
        ok = next ? Deliver(std::move(*next)) : ReadAndDeliver(std::nullopt, false);
      } else if (target != current_index_) {
        ok = ReadAndDeliver(target, true);
      }
      if (!ok) return;
      lock.lock();
      continue;
    }
    if (playing_ != reported_playing_) {
      lock.unlock();
      ReportPlaying();
      lock.lock();
      continue;
    }
    if (!playing_) {
      changed_.wait(lock);  // any control notifies; the loop looks again
      continue;
    }
    if (!pending_) {
      lock.unlock();
      PlaybackFrame frame;
      bool end = false;
      try {
        end = !source_->Next(&frame.frame);
      } catch (const std::exception& e) {
        Pause();
        ReportPlaying();
        if (events_.error) events_.error(e.what());
        lock.lock();
        continue;
      }
      lock.lock();
      if (end) {
        if (loop_ && frame_count_ != 0) {
          if (seek_ < 0) seek_ = 0;
          continue;
        }
        playing_ = false;
        lock.unlock();
        ReportPlaying();
        if (events_.end_reached) events_.end_reached();
        lock.lock();
        continue;
      }
      pending_ = std::move(frame);
      continue;  // controls that came while decoding go first
    }
    if (paced_) {
      const double frame_time_s = pending_->frame.left_time_s;
      if (reanchor_) {
        reanchor_ = false;
        // Continue from the frame on screen, so its successor is one interval away.
        Reanchor(current_index_ >= 0 ? current_time_s_ : frame_time_s);
      }
      const Clock::time_point due = DueTime(frame_time_s);
      const Clock::time_point now = Clock::now();
      if (now < due) {
        changed_.wait_until(lock, due);
        continue;
      }
      if (now - due > kMaxLag) Reanchor(frame_time_s);
    }
    PlaybackFrame frame = std::move(*pending_);
    pending_.reset();
    if (pause_after_ >= 0 && frame.frame.index >= pause_after_) {
      playing_ = false;
      pause_after_ = -1;
    }
    lock.unlock();
    if (!Deliver(std::move(frame))) return;
    lock.lock();
  }
}

bool PacedPlayback::ReadAndDeliver(std::optional<int64_t> seek_to, bool restart) {
  PlaybackFrame frame;
  frame.restart = restart;
  try {
    if (seek_to) source_->Seek(*seek_to);
    if (!source_->Next(&frame.frame)) {
      if (events_.end_reached) events_.end_reached();
      return true;
    }
  } catch (const std::exception& e) {
    Pause();
    ReportPlaying();
    if (events_.error) events_.error(e.what());
    return true;
  }
  return Deliver(std::move(frame));
}

bool PacedPlayback::Deliver(PlaybackFrame&& frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    current_index_ = frame.frame.index;
    current_time_s_ = frame.frame.left_time_s;
  }
  // Latency counts from here, when the frame is due, as a live camera's would from capture;
  // the time a read-ahead frame waited for its turn is not the display's.
  frame.read_at = Clock::now();
  const bool ok = (*deliver_)(std::move(frame));
  ReportPlaying();  // PauseAfter() may have stopped playback on this frame
  return ok;
}

PacedPlayback::Clock::time_point PacedPlayback::DueTime(double time_s) const {
  const double wall_s = (time_s - anchor_media_s_) / rate_;
  return anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(std::max(0.0, wall_s)));
}

void PacedPlayback::Reanchor(double media_time_s) {
  anchor_wall_ = Clock::now();
  anchor_media_s_ = media_time_s;
}

void PacedPlayback::ReportPlaying() {
  bool playing = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (playing_ == reported_playing_) return;
    reported_playing_ = playing = playing_;
  }
  if (events_.playing_changed) events_.playing_changed(playing);
}

}  // namespace lookout
