#pragma once

// Fake cameras for the live tests: images at a fixed rate with a known phase, a stream that
// ends after so many images, an open that fails so many times before it works.

#include "core/live/camera_stream.h"
#include "core/util/check.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>

namespace lookout::testing {

struct FakeCameraPlan {
  double fps = 20.0;
  double phase_s = 0.0;      // images come at epoch + phase + k / fps
  int fail_opens = 0;        // the first this many opens throw
  int images_per_open = -1;  // the stream ends after this many images (-1: never)
  int rows = 48, cols = 64;
};

// Shared between the opener and the test: counts opens and which image is next.
struct FakeCameraState {
  std::atomic<int> opens{0};
  std::atomic<bool> unplugged{false};  // opens fail and streams end while true
};

class FakeGrabber : public FrameGrabber {
 public:
  FakeGrabber(const FakeCameraPlan& plan, FakeCameraState* state,
              std::chrono::steady_clock::time_point epoch)
      : plan_(plan), state_(state), epoch_(epoch) {}

  bool Grab(cv::Mat* bgr) override {
    if (state_->unplugged || (plan_.images_per_open >= 0 && delivered_ >= plan_.images_per_open)) {
      return false;
    }
    // The next image on the fake camera's own clock (a quarter period late still counts, so
    // cameras started a moment apart begin with the same image).
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
    int64_t k = static_cast<int64_t>(std::ceil((now - plan_.phase_s) * plan_.fps - 0.25));
    if (k <= last_k_) k = last_k_ + 1;
    last_k_ = k;
    captured_ = epoch_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(plan_.phase_s + k / plan_.fps));
    std::this_thread::sleep_until(captured_);
    *bgr = cv::Mat(plan_.rows, plan_.cols, CV_8UC3, cv::Scalar::all(static_cast<double>(k % 256)));
    ++delivered_;
    return true;
  }
  // Image k was taken at its instant on the fake camera's clock, and says so, as a camera
  // that stamps its images: pairing does not depend on how late a busy machine ran the grab.
  std::optional<std::chrono::steady_clock::time_point> CaptureTime() const override {
    return captured_;
  }

 private:
  FakeCameraPlan plan_;
  FakeCameraState* state_;
  std::chrono::steady_clock::time_point epoch_;
  int delivered_ = 0;
  int64_t last_k_ = -1;
  std::chrono::steady_clock::time_point captured_;
};

inline CameraStream::Opener FakeOpener(FakeCameraPlan plan, FakeCameraState* state,
                                       std::chrono::steady_clock::time_point epoch) {
  return [plan, state, epoch]() -> std::unique_ptr<FrameGrabber> {
    const int open = state->opens++;
    LOOKOUT_CHECK(open >= plan.fail_opens && !state->unplugged) << "fake camera: not there";
    return std::make_unique<FakeGrabber>(plan, state, epoch);
  };
}

}  // namespace lookout::testing
