#include "core/io/frame_index.h"
#include "core/io/recording.h"
#include "core/util/check.h"
#include "core/util/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>

namespace lookout {
namespace {

// Forward jumps up to this many frames decode through instead of seeking: OpenCV's seek itself
// lands up to 16 frames early and decodes forward.
constexpr int64_t kMaxForwardDecode = 16;

std::string JoinPath(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

// CAP_PROP_FRAME_COUNT as a count, or -1 when it is not one. OpenCV derives it from the
// Matroska duration, which an unfinalised file (killed writer) lacks: it then reads as a large
// negative number.
int64_t ReportedFrameCount(const cv::VideoCapture& capture) {
  const double count = capture.get(cv::CAP_PROP_FRAME_COUNT);
  if (!std::isfinite(count) || count < 0.0 || count > 1e12 || count != std::floor(count)) {
    return -1;
  }
  return static_cast<int64_t>(count);
}

}  // namespace

RecordingInfo ParseRecordingInfo(const std::string& yaml_text, const std::string& path) {
  const YAML::Node root = ParseYamlText(yaml_text, path);
  const YamlFields fields(root, path, "");
  for (const char* key : {"format_version", "fps", "width_px", "height_px"}) {
    if (!fields.Has(key)) fields.Fail(key, "missing (the recording is incomplete or damaged)");
  }
  const int version = fields.Int("format_version", 1, 0, 1 << 30);
  if (version != 1) {
    fields.Fail("format_version", std::to_string(version) +
                                      " is not supported; this Lookout reads version 1 "
                                      "(a newer Lookout wrote this recording?)");
  }
  RecordingInfo info;
  info.source = fields.String("source", info.source);
  info.created_utc = fields.String("created_utc", "");
  info.fps = fields.Double("fps");
  if (!(info.fps > 0.0)) fields.Fail("fps", "must be positive");
  info.width_px = fields.Int("width_px", 0, 1, 1 << 16);
  info.height_px = fields.Int("height_px", 0, 1, 1 << 16);
  info.video_codec = fields.String("video_codec", info.video_codec);
  return info;
}

namespace {

// One of the two videos, read frame by frame; knows which frame it decodes next.
class VideoStream {
 public:
  VideoStream(std::string path, std::string side)
      : path_(std::move(path)), side_(std::move(side)) {}

  // Throws naming the file when it is missing or not a readable video. Returns false for the
  // video of a recording without frames, accepted when `may_be_empty`: FFmpeg 5.1 cannot read
  // back a Matroska file that holds no frame (neither can ffprobe), so such a file, finalised
  // or from a writer killed before its first frame, counts as empty when it starts like
  // Matroska.
  bool Open(const RecordingInfo& info, bool may_be_empty) {
    LOOKOUT_CHECK(std::filesystem::is_regular_file(path_))
        << "the " << side_ << " video '" << path_
        << "' is missing; a recording needs both left.mkv and right.mkv";
    frame_interval_ms_ = 1000.0 / info.fps;
    if (!capture_.open(path_, cv::CAP_FFMPEG) || !capture_.isOpened()) {
      if (may_be_empty && StartsLikeMatroska()) {
        empty_ = true;
        return false;
      }
      Reopen();  // throws the error that names the file
    }
    const int width_px = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
    const int height_px = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
    LOOKOUT_CHECK(width_px == info.width_px && height_px == info.height_px)
        << "the " << side_ << " video '" << path_ << "' is " << width_px << "x" << height_px
        << " but recording.yaml says " << info.width_px << "x" << info.height_px;
    return true;
  }

  // CAP_PROP_FRAME_COUNT, or -1 when the file was not finalised.
  int64_t ReportedCount() const { return empty_ ? 0 : ReportedFrameCount(capture_); }

  // Counts the frames that decode, from the start, with a capture of its own.
  int64_t CountDecodable() const {
    if (empty_) return 0;
    cv::VideoCapture counter(path_, cv::CAP_FFMPEG);
    LOOKOUT_CHECK(counter.isOpened())
        << "cannot reopen the " << side_ << " video '" << path_ << "'";
    int64_t count = 0;
    while (counter.grab()) ++count;
    return count;
  }

  // Unfinalised files have no cues: OpenCV's seek there lands on wrong frames while
  // CAP_PROP_POS_FRAMES reports the requested one, so only sequential decoding is safe.
  void DisableSeeking() { seekable_ = false; }

  // Decodes frame `index` (which must exist); throws naming the file and the frame.
  cv::Mat Read(int64_t index) {
    const bool sought = PositionAt(index);
    // A fresh Mat each time: VideoCapture::read() reuses the buffer it is given, which the
    // caller may still share with the previous frame.
    cv::Mat image;
    const bool ok = capture_.read(image);
    LOOKOUT_CHECK(ok && !image.empty())
        << "frame " << index << " of the " << side_ << " video '" << path_
        << "' does not decode (the file is damaged or cut short)";
    ++next_index_;
    // The writer stamps frame i at i / fps. A damaged cluster makes the demuxer skip frames
    // silently, which would pair left and right images of different times: the time catches it
    // (and confirms every seek).
    const double time_ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    const double expected_ms = static_cast<double>(index) * frame_interval_ms_;
    const bool on_time = std::abs(time_ms - expected_ms) < 0.5 * frame_interval_ms_;
    if (!on_time && sought) {
      // The seek landed wrong after all: decode from the start from now on.
      seekable_ = false;
      Reopen();
      return Read(index);
    }
    LOOKOUT_CHECK(on_time) << "frame " << index << " of the " << side_ << " video '" << path_
                           << "' is missing or damaged: found the frame at " << time_ms / 1000.0
                           << " s where the one at " << expected_ms / 1000.0 << " s belongs";
    return image;
  }

  const std::string& path() const { return path_; }

 private:
  void Reopen() {
    capture_.release();
    const bool opened = capture_.open(path_, cv::CAP_FFMPEG);
    LOOKOUT_CHECK(opened && capture_.isOpened())
        << "the " << side_ << " video '" << path_
        << "' cannot be opened: it is not a Matroska video (FFV1, UT Video or H.264) or it is "
           "damaged";
    next_index_ = 0;
  }

  // Makes the next read return frame `index`; true when that took a seek (CAP_PROP_POS_FRAMES),
  // false when it decoded its way there.
  bool PositionAt(int64_t index) {
    if (index == next_index_) return false;
    const bool near_ahead = index > next_index_ && index - next_index_ <= kMaxForwardDecode;
    if (!near_ahead && seekable_) {
      capture_.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index));
      if (capture_.get(cv::CAP_PROP_POS_FRAMES) == static_cast<double>(index)) {
        next_index_ = index;
        return true;
      }
      // Landed elsewhere: decode from the start from now on.
      seekable_ = false;
      Reopen();
    } else if (index < next_index_) {
      Reopen();
    }
    while (next_index_ < index) {
      LOOKOUT_CHECK(capture_.grab())
          << "frame " << next_index_ << " of the " << side_ << " video '" << path_
          << "' does not decode (the file is damaged or cut short)";
      ++next_index_;
    }
    return false;
  }

  // True when the file begins with the EBML magic number of Matroska.
  bool StartsLikeMatroska() const {
    std::ifstream file(path_, std::ios::binary);
    unsigned char magic[4] = {0, 0, 0, 0};
    file.read(reinterpret_cast<char*>(magic), sizeof(magic));
    return file.good() && magic[0] == 0x1A && magic[1] == 0x45 && magic[2] == 0xDF &&
           magic[3] == 0xA3;
  }

  std::string path_;
  std::string side_;    // "left" or "right", for messages
  bool empty_ = false;  // a Matroska file without frames (see Open)
  double frame_interval_ms_ = 100.0;
  cv::VideoCapture capture_;
  int64_t next_index_ = 0;  // the frame the next read() returns
  bool seekable_ = true;
};

}  // namespace

struct RecordingReader::Impl {
  std::string dir;
  RecordingInfo info;
  std::vector<FrameTimes> times;  // one per frame; its size is the frame count
  bool index_rebuilt = false;
  std::vector<std::string> warnings;
  std::unique_ptr<VideoStream> left;
  std::unique_ptr<VideoStream> right;
  int64_t next_index = 0;

  int64_t frame_count() const { return static_cast<int64_t>(times.size()); }
  void Open();
};

void RecordingReader::Impl::Open() {
  LOOKOUT_CHECK(std::filesystem::is_directory(dir))
      << "the recording directory '" << dir << "' does not exist (or is not a directory)";
  const std::string info_path = JoinPath(dir, recording_files::kInfo);
  info = ParseRecordingInfo(ReadTextFile(info_path, "recording description"), info_path);
  const std::string frames_path = JoinPath(dir, recording_files::kFrames);
  FrameIndexFile index = ReadFrameIndex(frames_path);
  const int64_t rows = static_cast<int64_t>(index.rows.size());

  left = std::make_unique<VideoStream>(JoinPath(dir, recording_files::kLeftVideo), "left");
  right = std::make_unique<VideoStream>(JoinPath(dir, recording_files::kRightVideo), "right");
  // Only an index that lists no frame vouches for a video that does not open.
  const bool may_be_empty = index.exists && rows == 0;
  const bool left_has_frames = left->Open(info, may_be_empty);
  const bool right_has_frames = right->Open(info, may_be_empty);
  if (!left_has_frames || !right_has_frames) {
    warnings.push_back("recording '" + dir + "' holds no frames (its videos are empty)");
  }

  // Fast path: a complete index that agrees with both finalised videos. Otherwise (a killed
  // writer, a deleted or cut frames.csv) count the frames that actually decode.
  const int64_t left_reported = left->ReportedCount();
  const int64_t right_reported = right->ReportedCount();
  int64_t left_count = left_reported;
  int64_t right_count = right_reported;
  const bool trusted = index.complete && left_reported == rows && right_reported == rows;
  if (!trusted) {
    left_count = left->CountDecodable();
    right_count = right->CountDecodable();
  }
  for (VideoStream* video : {left.get(), right.get()}) {
    const int64_t reported = video == left.get() ? left_reported : right_reported;
    const int64_t decoded = video == left.get() ? left_count : right_count;
    if (reported != decoded) {
      video->DisableSeeking();
      warnings.push_back("'" + video->path() +
                         "' was not closed properly (writer killed?): random access decodes "
                         "from the start; `ffmpeg -i " +
                         video->path() + " -c copy fixed.mkv` restores fast seeking");
    }
  }

  // The writer flushes left, then right, then frames.csv: a kill can leave left one frame
  // ahead, never more. A larger difference is not a killed writer.
  LOOKOUT_CHECK(std::abs(left_count - right_count) <= 1)
      << "the videos of recording '" << dir << "' differ in length: '" << left->path() << "' has "
      << left_count << " frames, '" << right->path() << "' has " << right_count
      << "; they are not a stereo pair of one recording";
  const int64_t frame_count = std::min(left_count, right_count);
  if (left_count != right_count) {
    warnings.push_back("'" + (left_count > right_count ? left->path() : right->path()) +
                       "' has one frame more than the other video (writer killed?); frame " +
                       std::to_string(frame_count) + " is left out");
  }

  if (!index.exists) {
    index_rebuilt = true;
    warnings.push_back("'" + frames_path +
                       "' is missing or empty; frame times rebuilt as "
                       "index / fps");
  } else if (rows < frame_count) {
    index_rebuilt = true;
    warnings.push_back("'" + frames_path + "' lists " + std::to_string(rows) + " of " +
                       std::to_string(frame_count) + " frames" +
                       (index.problem.empty() ? std::string() : " (" + index.problem + ")") +
                       "; the missing times continue at 1 / fps");
  } else if (!index.complete) {
    // Enough rows for every frame: only a cut or bad line after the last one.
    warnings.push_back("'" + frames_path + "': " + index.problem + "; ignored");
  }
  if (rows > frame_count) {
    warnings.push_back("'" + frames_path + "' lists " + std::to_string(rows) +
                       " frames but the videos hold " + std::to_string(frame_count) +
                       "; the extra rows are ignored");
  }
  times = CompleteFrameTimes(std::move(index.rows), frame_count, info.fps);
}

RecordingReader::RecordingReader(const std::string& dir) : impl_(std::make_unique<Impl>()) {
  impl_->dir = dir;
  impl_->Open();
}

RecordingReader::~RecordingReader() = default;

const RecordingInfo& RecordingReader::info() const { return impl_->info; }
int64_t RecordingReader::frame_count() const { return impl_->frame_count(); }
const std::string& RecordingReader::dir() const { return impl_->dir; }

std::string RecordingReader::CalibrationPath() const {
  return JoinPath(impl_->dir, recording_files::kCalibration);
}
std::string RecordingReader::TruthPath() const {
  return JoinPath(impl_->dir, recording_files::kTruth);
}
bool RecordingReader::HasTruth() const { return std::filesystem::is_regular_file(TruthPath()); }
std::string RecordingReader::NavPath() const { return JoinPath(impl_->dir, recording_files::kNav); }
bool RecordingReader::HasNav() const { return std::filesystem::is_regular_file(NavPath()); }
bool RecordingReader::IndexWasRebuilt() const { return impl_->index_rebuilt; }
const std::vector<std::string>& RecordingReader::warnings() const { return impl_->warnings; }

bool RecordingReader::ReadNext(StereoFrame* frame) {
  LOOKOUT_CHECK(frame != nullptr) << "ReadNext needs a frame to fill";
  const int64_t index = impl_->next_index;
  if (index >= impl_->frame_count()) return false;
  StereoFrame result;
  result.index = index;
  result.left_time_s = impl_->times[static_cast<size_t>(index)].left_time_s;
  result.right_time_s = impl_->times[static_cast<size_t>(index)].right_time_s;
  result.left = impl_->left->Read(index);
  result.right = impl_->right->Read(index);
  *frame = std::move(result);
  impl_->next_index = index + 1;
  return true;
}

StereoFrame RecordingReader::Read(int64_t index) {
  LOOKOUT_CHECK(index >= 0 && index < impl_->frame_count())
      << "frame " << index << " is outside recording '" << impl_->dir << "' (0 to "
      << impl_->frame_count() - 1 << ")";
  Seek(index);
  StereoFrame frame;
  ReadNext(&frame);
  return frame;
}

void RecordingReader::Seek(int64_t index) {
  LOOKOUT_CHECK(index >= 0 && index <= impl_->frame_count())
      << "cannot seek to frame " << index << " of recording '" << impl_->dir << "' (0 to "
      << impl_->frame_count() << ")";
  impl_->next_index = index;
}

}  // namespace lookout
