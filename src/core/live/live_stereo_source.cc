#include "core/live/live_stereo_source.h"

#include "core/util/check.h"

#include <cmath>
#include <sstream>

namespace lookout {
namespace {

constexpr size_t kMaxReady = 4;  // pairs waiting for Next(); older ones are dropped

CameraStream::Opener OpenerFor(const std::string& spec_text, const GrabberOptions& grabber) {
  const SourceSpec spec = ParseSourceSpec(spec_text);
  return [spec, grabber] { return OpenGrabber(spec, grabber); };
}

}  // namespace

void LiveOptions::Check() const {
  LOOKOUT_CHECK(!left.empty()) << "left: no camera source given";
  LOOKOUT_CHECK(!right.empty()) << "right: no camera source given";
  LOOKOUT_CHECK(std::isfinite(pair_tolerance_s) && pair_tolerance_s >= 0.0 &&
                pair_tolerance_s <= 1.0)
      << "pair_tolerance_s must be in [0, 1] (0: half a frame period), got " << pair_tolerance_s;
  LOOKOUT_CHECK(std::isfinite(right_delay_s) && std::abs(right_delay_s) <= 5.0)
      << "right_delay_s must be within +-5 s, got " << right_delay_s;
  LOOKOUT_CHECK(std::isfinite(lost_after_s) && lost_after_s >= 0.1 && lost_after_s <= 60.0)
      << "lost_after_s must be in [0.1, 60], got " << lost_after_s;
  grabber.Check();
  reconnect.Check();
}

LiveStereoSource::LiveStereoSource(const LiveOptions& options)
    : LiveStereoSource(options, nullptr, nullptr) {}

LiveStereoSource::LiveStereoSource(const LiveOptions& options, CameraStream::Opener left,
                                   CameraStream::Opener right)
    : options_(options), epoch_(CameraStream::Clock::now()), pairer_(options.pair_tolerance_s) {
  options_.Check();
  // Video files played as cameras run on the live clock, so both stay in step.
  if (options_.grabber.file_epoch == CameraStream::Clock::time_point{}) {
    options_.grabber.file_epoch = epoch_;
  }
  if (!left) left = OpenerFor(options_.left, options_.grabber);
  if (!right) right = OpenerFor(options_.right, options_.grabber);
  CameraStream::Opener openers[2] = {std::move(left), std::move(right)};
  const std::string specs[2] = {options_.left, options_.right};
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = static_cast<int>(side);
    cameras_[s] = std::make_unique<CameraStream>(
        SideName(side), specs[s], std::move(openers[s]),
        [this, side](TimedImage&& image) { OnImage(side, std::move(image)); }, options_.reconnect,
        epoch_);
  }
  for (int s = 0; s < 2; ++s) running_[s] = cameras_[s].get();
}

LiveStereoSource::~LiveStereoSource() { Stop(); }

void LiveStereoSource::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  ready_.notify_all();
  for (auto& camera : cameras_) {
    if (camera) camera->Stop();
  }
}

void LiveStereoSource::OnImage(Side side, TimedImage&& image) {
  const int s = static_cast<int>(side);
  const int other = 1 - s;
  if (side == Side::kRight) image.time_s -= options_.right_delay_s;
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_) return;
  last_image_s_[s] = image.time_s;
  // Lost by its own account (the stream ended or failed: at once) or silent too long.
  const CameraStream* other_camera = running_[other].load();
  const bool other_down = other_camera != nullptr && other_camera->state() == CameraState::kLost;
  const bool other_lost =
      other_down ||
      (last_image_s_[other] < 0.0 ? image.time_s > options_.lost_after_s
                                  : image.time_s - last_image_s_[other] > options_.lost_after_s);
  if (other_lost) {
    // Shown alone; what the pairer holds of either side is stale by now.
    pairer_.Clear(Side::kLeft);
    pairer_.Clear(Side::kRight);
    StereoFrame frame;
    (side == Side::kLeft ? frame.left : frame.right) = image.image;
    frame.left_time_s = frame.right_time_s = image.time_s;
    ++single_frames_;
    Emit(std::move(frame));
    return;
  }
  pairer_.Push(side, std::move(image));
  while (auto pair = pairer_.Pop()) {
    StereoFrame frame;
    frame.left = std::move(pair->first.image);
    frame.right = std::move(pair->second.image);
    frame.left_time_s = pair->first.time_s;
    frame.right_time_s = pair->second.time_s;
    Emit(std::move(frame));
  }
}

// Called with mutex_ held.
void LiveStereoSource::Emit(StereoFrame&& frame) {
  frame.index = next_index_++;
  ready_frames_.push_back(std::move(frame));
  while (ready_frames_.size() > kMaxReady) {
    ready_frames_.pop_front();
    ++dropped_;
  }
  ready_.notify_all();
}

bool LiveStereoSource::Next(StereoFrame* frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait(lock, [this] { return stopped_ || !ready_frames_.empty(); });
  if (stopped_) return false;
  *frame = std::move(ready_frames_.front());
  ready_frames_.pop_front();
  return true;
}

bool LiveStereoSource::NextFor(StereoFrame* frame, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [this] { return stopped_ || !ready_frames_.empty(); }) ||
      stopped_) {
    return false;
  }
  *frame = std::move(ready_frames_.front());
  ready_frames_.pop_front();
  return true;
}

std::string LiveStereoSource::Describe() const {
  std::ostringstream text;
  text << "live cameras " << options_.left << " | " << options_.right;
  return text.str();
}

double LiveStereoSource::NowS() const {
  return std::chrono::duration<double>(CameraStream::Clock::now() - epoch_).count();
}

LiveStatus LiveStereoSource::status() const {
  LiveStatus status;
  for (int s = 0; s < 2; ++s) status.cameras[s] = cameras_[s]->status();
  std::lock_guard<std::mutex> lock(mutex_);
  status.pairing = pairer_.stats();
  status.single_frames = single_frames_;
  status.dropped = dropped_;
  return status;
}

}  // namespace lookout
