#include "core/io/frame_index.h"
#include "core/io/nav_log.h"
#include "core/io/recording.h"
#include "core/util/check.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/frame.h>
#include <libavutil/opt.h>
}

// Why the videos are written with libav and not cv::VideoWriter (measured with OpenCV 4.6 and
// FFmpeg 5.1, Debian 12):
//  - cv::VideoWriter(CAP_FFMPEG, FFV1) encodes a keyframe every 12 frames (gop_size is fixed
//    in OpenCV), and FFmpeg's Matroska muxer keeps the current cluster in memory until the next
//    keyframe starts a new one, behind a 32 KiB write buffer. A SIGKILL therefore loses the last
//    12-13 frames, and a writer killed within its first 12 frames leaves an empty file.
//  - OPENCV_FFMPEG_WRITER_OPTIONS does not help: OpenCV 4.6 uses that dictionary only to pick
//    the encoder and hardware acceleration; it passes neither codec options (g) nor muxer
//    options (cluster_size_limit, flush_packets) on.
//  - Reading an unfinalised Matroska file works: OpenCV's CAP_FFMPEG decodes every complete
//    frame and drops a cut last one. CAP_PROP_FRAME_COUNT is then garbage (negative) and
//    CAP_PROP_POS_FRAMES seeking lands on wrong frames while reporting the right position, so
//    the reader counts and reads such files sequentially (recording_reader.cc).
// So each frame here is an FFV1 keyframe in its own Matroska cluster, and the cluster and the
// file buffer are flushed after every frame: after a kill every frame whose Write() returned is
// in both videos, and frames.csv (flushed after the videos) never lists more frames than they
// hold. Files stay ordinary FFV1 version 3 (with slice CRCs) in Matroska, lossless from BGR,
// with cues written on Close(), so ffmpeg and VLC play them and OpenCV seeks them frame-exactly.
// Not covered: power loss (nothing is fsync'ed), where the OS may lose its unwritten pages.

namespace lookout {
namespace {

std::string AvErrorText(int error) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(error, text, sizeof(text));
  return text;
}

// One FFV1 video in Matroska, written frame by frame and flushed after each frame.
class MatroskaVideoWriter {
 public:
  MatroskaVideoWriter(const std::string& path, const RecordingInfo& info)
      : path_(path), codec_name_(info.video_codec) {
    try {
      Open(info);
    } catch (...) {
      Free();
      throw;
    }
  }
  ~MatroskaVideoWriter() { Free(); }
  MatroskaVideoWriter(const MatroskaVideoWriter&) = delete;
  MatroskaVideoWriter& operator=(const MatroskaVideoWriter&) = delete;

  // Encodes one BGR image (already checked to match the size) and flushes it to the file.
  void Write(const cv::Mat& bgr) {
    Check(av_frame_make_writable(frame_), "prepare a frame");
    FillFrame(bgr);
    frame_->pts = next_pts_++;
    Check(avcodec_send_frame(codec_, frame_), "encode a frame");
    WritePackets();
    // A null packet ends the Matroska cluster, so the frame leaves the muxer's memory now.
    Check(av_write_frame(format_, nullptr), "flush the cluster");
    avio_flush(format_->pb);
    Check(format_->pb->error, "write");
  }

  // Writes the cues and the duration; the file is then complete.
  void Close() {
    if (format_ == nullptr) return;
    Check(avcodec_send_frame(codec_, nullptr), "finish encoding");
    WritePackets();
    Check(av_write_trailer(format_), "write the trailer");
    Check(avio_closep(&format_->pb), "close");
    Free();
  }

 private:
  void Open(const RecordingInfo& info) {
    const AVCodec* codec = FindEncoder();
    Check(avformat_alloc_output_context2(&format_, nullptr, "matroska", path_.c_str()),
          "set up Matroska for");
    stream_ = avformat_new_stream(format_, nullptr);
    LOOKOUT_CHECK(stream_ != nullptr) << "cannot add a video stream to '" << path_ << "'";
    codec_ = avcodec_alloc_context3(codec);
    LOOKOUT_CHECK(codec_ != nullptr) << "out of memory setting up '" << path_ << "'";

    const AVRational frame_rate = av_d2q(info.fps, 1 << 20);
    codec_->width = info.width_px;
    codec_->height = info.height_px;
    codec_->time_base = av_inv_q(frame_rate);
    codec_->framerate = frame_rate;
    codec_->gop_size = 1;  // every frame a keyframe: any frame decodes on its own
    codec_->max_b_frames = 0;
    codec_->thread_count = 0;
    codec_->thread_type = FF_THREAD_SLICE;
    if (codec_name_ == "ffv1") {
      codec_->pix_fmt = AV_PIX_FMT_BGR0;
      codec_->level = 3;  // FFV1 version 3: slices (threaded coding) and per-slice CRCs
      av_opt_set_int(codec_->priv_data, "slicecrc", 1, 0);
    } else if (codec_name_ == "utvideo") {
      codec_->pix_fmt = AV_PIX_FMT_GBRP;
    } else {
      // Full-range BT.601 4:4:4, what cv::COLOR_BGR2YCrCb computes: no chroma subsampling,
      // since matching compares colours pixel by pixel (Eq. 3-2).
      codec_->pix_fmt = AV_PIX_FMT_YUVJ444P;
      codec_->color_range = AVCOL_RANGE_JPEG;
      codec_->colorspace = AVCOL_SPC_BT470BG;
      av_opt_set(codec_->priv_data, "preset", "ultrafast", 0);
      av_opt_set(codec_->priv_data, "tune", "zerolatency", 0);  // each frame's packet at once
      av_opt_set_int(codec_->priv_data, "crf", info.h264_crf, 0);
    }
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) {
      codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    Check(avcodec_open2(codec_, codec, nullptr), "open the FFV1 encoder for");
    Check(avcodec_parameters_from_context(stream_->codecpar, codec_), "configure");
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = frame_rate;  // becomes the track's DefaultDuration

    Check(avio_open(&format_->pb, path_.c_str(), AVIO_FLAG_WRITE), "create");
    Check(avformat_write_header(format_, nullptr), "write the header of");
    avio_flush(format_->pb);

    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    LOOKOUT_CHECK(frame_ != nullptr && packet_ != nullptr)
        << "out of memory setting up '" << path_ << "'";
    frame_->format = codec_->pix_fmt;
    frame_->width = info.width_px;
    frame_->height = info.height_px;
    Check(av_frame_get_buffer(frame_, 0), "allocate a frame for");
  }

  const AVCodec* FindEncoder() const {
    const AVCodec* codec = codec_name_ == "ffv1"      ? avcodec_find_encoder(AV_CODEC_ID_FFV1)
                           : codec_name_ == "utvideo" ? avcodec_find_encoder(AV_CODEC_ID_UTVIDEO)
                                                      : avcodec_find_encoder_by_name("libx264");
    LOOKOUT_CHECK(codec != nullptr)
        << "cannot write '" << path_ << "': this FFmpeg has no " << codec_name_ << " encoder";
    return codec;
  }

  // Converts BGR into the encoder's pixel format, straight into the frame's planes.
  void FillFrame(const cv::Mat& bgr) {
    const auto plane = [&](int i) {
      return cv::Mat(frame_->height, frame_->width, CV_8UC1, frame_->data[i],
                     static_cast<size_t>(frame_->linesize[i]));
    };
    if (codec_->pix_fmt == AV_PIX_FMT_BGR0) {
      // BGR0 has BGR's byte order plus an unused byte, so this copy is the only conversion.
      cv::Mat bgr0(frame_->height, frame_->width, CV_8UC4, frame_->data[0],
                   static_cast<size_t>(frame_->linesize[0]));
      cv::cvtColor(bgr, bgr0, cv::COLOR_BGR2BGRA);
    } else if (codec_->pix_fmt == AV_PIX_FMT_GBRP) {
      cv::Mat planes[3] = {plane(1), plane(0), plane(2)};  // B, G, R
      cv::split(bgr, planes);
      // split() writes into the given Mats only when they already have the right size.
    } else {
      cv::Mat ycrcb;
      cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
      cv::Mat planes[3] = {plane(0), plane(2), plane(1)};  // Y, Cr (V), Cb (U)
      cv::split(ycrcb, planes);
    }
  }

  void WritePackets() {
    for (;;) {
      const int result = avcodec_receive_packet(codec_, packet_);
      if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) return;
      Check(result, "encode a frame");
      av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      // One stream, so no interleaving: av_write_frame hands the packet on at once.
      const int written = av_write_frame(format_, packet_);
      av_packet_unref(packet_);
      Check(written, "write a frame to");
    }
  }

  void Check(int result, const char* what) const {
    LOOKOUT_CHECK(result >= 0) << "cannot " << what << " video '" << path_
                               << "': " << AvErrorText(result);
  }

  void Free() {
    av_packet_free(&packet_);
    av_frame_free(&frame_);
    avcodec_free_context(&codec_);
    if (format_ != nullptr) {
      if (format_->pb != nullptr) avio_closep(&format_->pb);
      avformat_free_context(format_);
      format_ = nullptr;
    }
  }

  std::string path_;
  std::string codec_name_;
  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;  // owned by format_
  AVCodecContext* codec_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  int64_t next_pts_ = 0;
};

std::string NowUtcIso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

// The shortest decimal that reads back as `value` (yaml-cpp would print 29.97 as
// 29.969999999999999).
std::string ShortestDecimal(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

std::string JoinPath(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

// Writes `contents` to `path` (replacing it), or throws naming the path.
void WriteTextFile(const std::string& path, const std::string& contents) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << contents;
  file.flush();
  LOOKOUT_CHECK(file.good()) << "cannot write '" << path << "'";
}

std::string InfoYaml(const RecordingInfo& info) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << 1;
  out << YAML::Key << "source" << YAML::Value << info.source;
  out << YAML::Key << "created_utc" << YAML::Value << info.created_utc;
  out << YAML::Key << "fps" << YAML::Value << ShortestDecimal(info.fps);
  out << YAML::Key << "width_px" << YAML::Value << info.width_px;
  out << YAML::Key << "height_px" << YAML::Value << info.height_px;
  out << YAML::Key << "video_codec" << YAML::Value << info.video_codec;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

namespace {

// Runs one job at a time for its owner, who then waits for it: the right video's encoding
// beside the left's. One thread for the recording's life, not one per frame (a long watch's
// thread count stays flat, issue 25).
class HelperThread {
 public:
  HelperThread() : thread_([this] { Run(); }) {}
  ~HelperThread() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void Start(std::function<void()> job) {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(job);
    done_ = false;
    wake_.notify_all();
  }
  // Waits for the job started last; rethrows what it threw.
  void Wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [this] { return done_; });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return stopping_ || job_; });
      if (stopping_) return;
      std::function<void()> job = std::move(job_);
      job_ = nullptr;
      lock.unlock();
      std::exception_ptr error;
      try {
        job();
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      error_ = error;
      done_ = true;
      wake_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::function<void()> job_;
  std::exception_ptr error_;
  bool done_ = true;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the rest is there
};

}  // namespace

struct RecordingWriter::Impl {
  std::unique_ptr<MatroskaVideoWriter> left;
  std::unique_ptr<MatroskaVideoWriter> right;
  HelperThread right_encoder;
  std::ofstream frames_csv;
  std::ofstream truth;  // opened by the first AppendTruth()
  std::ofstream nav;    // opened by the first AppendNav()
};

RecordingWriter::RecordingWriter(const std::string& dir, const RecordingInfo& info,
                                 const std::string& calibration_yaml)
    : dir_(dir), info_(info), impl_(std::make_unique<Impl>()) {
  LOOKOUT_CHECK(info_.fps > 0.0 && std::isfinite(info_.fps))
      << "recording '" << dir_ << "': fps must be positive, got " << info_.fps;
  LOOKOUT_CHECK(info_.width_px > 0 && info_.height_px > 0)
      << "recording '" << dir_ << "': image size must be positive, got " << info_.width_px << "x"
      << info_.height_px;
  LOOKOUT_CHECK(info_.video_codec == "ffv1" || info_.video_codec == "utvideo" ||
                info_.video_codec == "h264")
      << "recording '" << dir_ << "': video_codec must be ffv1, utvideo or h264, got '"
      << info_.video_codec << "'";
  LOOKOUT_CHECK(info_.h264_crf >= 0 && info_.h264_crf <= 51)
      << "recording '" << dir_ << "': h264_crf must be in [0, 51], got " << info_.h264_crf;
  if (info_.created_utc.empty()) info_.created_utc = NowUtcIso8601();

  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  LOOKOUT_CHECK(!error && std::filesystem::is_directory(dir_))
      << "cannot create the recording directory '" << dir_ << "'"
      << (error ? ": " + error.message() : std::string());
  // Optional files of an earlier recording in the same directory would describe other frames.
  std::filesystem::remove(JoinPath(dir_, recording_files::kTruth), error);
  std::filesystem::remove(JoinPath(dir_, recording_files::kNav), error);
  std::filesystem::remove(JoinPath(dir_, recording_files::kScenario), error);

  WriteTextFile(JoinPath(dir_, recording_files::kInfo), InfoYaml(info_));
  WriteTextFile(JoinPath(dir_, recording_files::kCalibration), calibration_yaml);

  const std::string frames_path = JoinPath(dir_, recording_files::kFrames);
  impl_->frames_csv.open(frames_path, std::ios::binary | std::ios::trunc);
  impl_->frames_csv << kFrameIndexHeader << '\n';
  impl_->frames_csv.flush();
  LOOKOUT_CHECK(impl_->frames_csv.good()) << "cannot write '" << frames_path << "'";

  impl_->left =
      std::make_unique<MatroskaVideoWriter>(JoinPath(dir_, recording_files::kLeftVideo), info_);
  impl_->right =
      std::make_unique<MatroskaVideoWriter>(JoinPath(dir_, recording_files::kRightVideo), info_);
}

RecordingWriter::~RecordingWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    // A destructor must not throw; the frames written so far stay readable.
    std::cerr << "lookout: closing recording '" << dir_ << "' failed: " << e.what() << "\n";
  }
}

void RecordingWriter::Write(const StereoFrame& frame) {
  LOOKOUT_CHECK(!closed_) << "recording '" << dir_ << "' is closed; cannot write a frame";
  const cv::Size expected(info_.width_px, info_.height_px);
  for (const cv::Mat* image : {&frame.left, &frame.right}) {
    const char* side = image == &frame.left ? "left" : "right";
    LOOKOUT_CHECK(image->type() == CV_8UC3)
        << "recording '" << dir_ << "': the " << side << " image of frame " << frames_written_
        << " is not 8-bit BGR (CV_8UC3)";
    LOOKOUT_CHECK(image->size() == expected)
        << "recording '" << dir_ << "': the " << side << " image of frame " << frames_written_
        << " is " << image->cols << "x" << image->rows << ", the recording is " << expected.width
        << "x" << expected.height;
  }
  // Both cameras encoded at once: a pair takes as long as one image, not two.
  impl_->right_encoder.Start([&] { impl_->right->Write(frame.right); });
  std::string left_failure;
  try {
    impl_->left->Write(frame.left);
  } catch (const std::exception& e) {
    left_failure = e.what();
  }
  impl_->right_encoder.Wait();  // rethrows the right video's failure
  if (!left_failure.empty()) throw Error(left_failure);
  // After the videos: a kill in between leaves a frame without a row, which the reader
  // rebuilds, never a row without a frame.
  impl_->frames_csv << FormatFrameIndexLine(frames_written_,
                                            {frame.left_time_s, frame.right_time_s});
  impl_->frames_csv.flush();
  LOOKOUT_CHECK(impl_->frames_csv.good())
      << "cannot write '" << JoinPath(dir_, recording_files::kFrames) << "'";
  ++frames_written_;
}

void RecordingWriter::AppendTruth(const std::string& json_line) {
  const std::string path = JoinPath(dir_, recording_files::kTruth);
  LOOKOUT_CHECK(!closed_) << "recording '" << dir_ << "' is closed; cannot append to '" << path
                          << "'";
  LOOKOUT_CHECK(json_line.find('\n') == std::string::npos)
      << "a line for '" << path << "' must not contain a newline";
  if (!impl_->truth.is_open()) impl_->truth.open(path, std::ios::binary | std::ios::app);
  impl_->truth << json_line << '\n';
  impl_->truth.flush();
  LOOKOUT_CHECK(impl_->truth.good()) << "cannot write '" << path << "'";
}

void RecordingWriter::AppendNav(double time_s, const std::string& sentence) {
  const std::string path = JoinPath(dir_, recording_files::kNav);
  LOOKOUT_CHECK(!closed_) << "recording '" << dir_ << "' is closed; cannot append to '" << path
                          << "'";
  const std::string line = FormatNavLogLine(time_s, sentence);
  if (!impl_->nav.is_open()) impl_->nav.open(path, std::ios::binary | std::ios::app);
  impl_->nav << line << '\n';
  impl_->nav.flush();
  LOOKOUT_CHECK(impl_->nav.good()) << "cannot write '" << path << "'";
}

void RecordingWriter::WriteScenario(const std::string& scenario_yaml) {
  LOOKOUT_CHECK(!closed_) << "recording '" << dir_ << "' is closed; cannot write "
                          << recording_files::kScenario;
  WriteTextFile(JoinPath(dir_, recording_files::kScenario), scenario_yaml);
}

void RecordingWriter::Close() {
  if (closed_) return;
  closed_ = true;
  impl_->frames_csv.close();
  if (impl_->truth.is_open()) impl_->truth.close();
  if (impl_->nav.is_open()) impl_->nav.close();
  // Close both even if the first fails, then report the first failure.
  std::string failure;
  for (std::unique_ptr<MatroskaVideoWriter>* video : {&impl_->left, &impl_->right}) {
    try {
      if (*video) (*video)->Close();
    } catch (const std::exception& e) {
      if (failure.empty()) failure = e.what();
    }
    video->reset();
  }
  if (!failure.empty()) throw Error(failure);
}

}  // namespace lookout
