#include "core/io/recording_source.h"

#include <sstream>

namespace lookout {

RecordingSource::RecordingSource(const std::string& dir) : reader_(dir) {}

bool RecordingSource::Next(StereoFrame* frame) { return reader_.ReadNext(frame); }

int64_t RecordingSource::FrameCount() const { return reader_.frame_count(); }

bool RecordingSource::Seek(int64_t index) {
  reader_.Seek(index);
  return true;
}

std::string RecordingSource::Describe() const {
  const RecordingInfo& info = reader_.info();
  std::ostringstream out;
  out << "recording " << reader_.dir() << " (" << reader_.frame_count() << " frames, "
      << info.width_px << "x" << info.height_px << ", " << info.fps << " fps)";
  return out.str();
}

}  // namespace lookout
