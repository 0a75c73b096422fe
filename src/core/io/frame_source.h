#pragma once

#include "core/io/stereo_frame.h"

#include <cstdint>
#include <string>

namespace lookout {

// Where stereo frames come from: a recording, live cameras, the simulator. The source thread
// pulls frames from one of these (GUIDE §3); pacing, rate and loop are built on top of it.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  // Fills `frame` with the next pair; false at the end (or when a live source stops).
  // Throws lookout::Error when the source fails (a frame that does not decode, a lost camera).
  virtual bool Next(StereoFrame* frame) = 0;
  // How many frames the source holds, or -1 for a live source.
  virtual int64_t FrameCount() const { return -1; }
  // Makes the next Next() return frame `index` (0 <= index <= FrameCount()); false when the
  // source cannot seek (live sources).
  virtual bool Seek(int64_t index) {
    (void)index;
    return false;
  }
  // One line for status bars and messages, e.g. "recording /data/run1 (600 frames, 10 fps)".
  virtual std::string Describe() const = 0;
};

}  // namespace lookout
