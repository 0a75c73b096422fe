#include "gui/camera_probe.h"

#include "core/live/frame_grabber.h"
#include "core/live/source_spec.h"

#include <algorithm>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace lookout::gui {
namespace {

// Previews more often than this would only cost the camera's thread time.
constexpr double kPreviewIntervalS = 0.2;

}  // namespace

void ProbePairing::Push(Side side, double time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  TimedImage stamp;  // the times are what is paired; the images stay with the probes
  stamp.time_s = time_s;
  pairer_.Push(side, std::move(stamp));
  while (pairer_.Pop()) {
  }
}

void ProbePairing::Reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  pairer_ = StereoPairer();
}

PairingStats ProbePairing::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pairer_.stats();
}

CameraProbe::CameraProbe(Side side, const std::string& spec, std::shared_ptr<ProbePairing> pairing)
    : spec_(spec), newest_(std::make_shared<Newest>()) {
  const SourceSpec parsed = ParseSourceSpec(spec);
  CameraStream::Opener opener = [parsed] { return OpenGrabber(parsed, GrabberOptions{}); };
  // The sink owns what it writes to, so it may outlive this probe's members.
  CameraStream::Sink sink = [side, newest = newest_, pairing](TimedImage&& image) {
    pairing->Push(side, image.time_s);
    {
      std::lock_guard<std::mutex> lock(newest->mutex);
      newest->image_size = image.image.size();
      if (image.time_s - newest->preview_time_s < kPreviewIntervalS) return;
      newest->preview_time_s = image.time_s;
    }
    const double scale = std::min(double(kPreviewSize.width) / image.image.cols,
                                  double(kPreviewSize.height) / image.image.rows);
    cv::Mat preview;  // a new buffer: the dialog may still hold the one before
    cv::resize(image.image, preview, cv::Size(), scale, scale, cv::INTER_AREA);
    std::lock_guard<std::mutex> lock(newest->mutex);
    newest->preview = preview;
  };
  stream_ = std::make_unique<CameraStream>(SideName(side), spec, std::move(opener), std::move(sink),
                                           ReconnectOptions{}, pairing->epoch());
}

CameraProbe::~CameraProbe() = default;

CameraProbe::Snapshot CameraProbe::snapshot() const {
  Snapshot snapshot;
  snapshot.status = stream_->status();
  std::lock_guard<std::mutex> lock(newest_->mutex);
  snapshot.preview = newest_->preview;  // shared: the sink replaces it, never writes into it
  snapshot.image_size = newest_->image_size;
  return snapshot;
}

}  // namespace lookout::gui
