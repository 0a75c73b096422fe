#pragma once

#include "core/geometry/rig.h"
#include "core/live/camera_stream.h"
#include "core/live/stereo_pairer.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include <opencv2/core.hpp>

namespace lookout::gui {

// The times of both tested cameras on one clock, paired as the live source pairs them, so the
// connect dialog can show their offset before connecting. Thread-safe.
class ProbePairing {
 public:
  ProbePairing() : epoch_(CameraStream::Clock::now()) {}

  CameraStream::Clock::time_point epoch() const { return epoch_; }
  void Push(Side side, double time_s);
  // Forgets what was paired (a camera was tested anew).
  void Reset();
  PairingStats stats() const;

 private:
  const CameraStream::Clock::time_point epoch_;
  mutable std::mutex mutex_;
  StereoPairer pairer_;
};

// The connect dialog's "Test" of one camera (issue 8): the camera opened on a thread of its own
// (core CameraStream: it reopens a failed camera with back-off and says why it failed), its
// newest image kept as a small preview. Plain C++: no Qt.
class CameraProbe {
 public:
  struct Snapshot {
    CameraStatus status;
    cv::Mat preview;      // the newest image, scaled to fit kPreviewSize; empty before one
    cv::Size image_size;  // of the camera's images; empty before one
  };
  static inline const cv::Size kPreviewSize{320, 180};

  // Starts opening `spec`. Throws lookout::Error naming the spec when it does not parse.
  CameraProbe(Side side, const std::string& spec, std::shared_ptr<ProbePairing> pairing);
  // Waits for the camera's thread (at most one read in progress): destroy it off the GUI
  // thread (DisposeLater).
  ~CameraProbe();
  CameraProbe(const CameraProbe&) = delete;
  CameraProbe& operator=(const CameraProbe&) = delete;

  Snapshot snapshot() const;
  const std::string& spec() const { return spec_; }

 private:
  // What the camera's thread leaves for the dialog; shared with the sink.
  struct Newest {
    std::mutex mutex;
    cv::Mat preview;
    cv::Size image_size;
    double preview_time_s = -1.0;
  };

  std::string spec_;
  std::shared_ptr<Newest> newest_;
  std::unique_ptr<CameraStream> stream_;
};

}  // namespace lookout::gui
