#pragma once

#include "core/io/frame_source.h"
#include "core/io/recording.h"

#include <cstdint>
#include <string>

namespace lookout {

// A recording on disk as a FrameSource: frames in order, as fast as they are pulled.
class RecordingSource : public FrameSource {
 public:
  // Opens the recording at `dir`; throws lookout::Error as RecordingReader does.
  explicit RecordingSource(const std::string& dir);

  bool Next(StereoFrame* frame) override;
  int64_t FrameCount() const override;
  // Throws lookout::Error when `index` is outside [0, FrameCount()].
  bool Seek(int64_t index) override;
  std::string Describe() const override;

  // The recording itself: info, calibration and truth paths, warnings.
  const RecordingReader& reader() const { return reader_; }

 private:
  RecordingReader reader_;
};

}  // namespace lookout
