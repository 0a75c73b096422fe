// `lookout horizon INPUT`: the sea-sky line (ch. 7.3) of every frame of an image, a folder of
// images, a video or a recording, to a CSV file; roll and pitch (ch. 7.2.3) for recordings,
// whose calibration says where the cameras are.
#include "cli/command.h"
#include "core/geometry/rig_io.h"
#include "core/horizon/sea_sky_line.h"
#include "core/horizon/ship_attitude.h"
#include "core/io/recording.h"
#include "core/util/check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace lookout::cli {
namespace {

namespace fs = std::filesystem;

struct HorizonArgs {
  std::string input;
  std::string output = "horizon.csv";
  std::string camera = "left";
  std::string overlay;
};

bool IsImageFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".ppm", ".pgm"}) {
    if (ext == known) return true;
  }
  return false;
}

// One frame source over the four kinds of input; next() gives frames in order.
class HorizonInput {
 public:
  explicit HorizonInput(const std::string& input) : input_(input) {
    const fs::path path(input);
    if (!fs::exists(path)) throw Error(input + ": no such file or directory");
    if (fs::is_directory(path)) {
      if (fs::exists(path / recording_files::kInfo) ||
          fs::exists(path / recording_files::kLeftVideo)) {
        recording_ = std::make_unique<RecordingReader>(input);
        rig_ = LoadRig(recording_->CalibrationPath());
        fps_ = recording_->info().fps;
        return;
      }
      for (const auto& entry : fs::directory_iterator(path)) {
        if (entry.is_regular_file() && IsImageFile(entry.path()))
          images_.push_back(entry.path().string());
      }
      std::sort(images_.begin(), images_.end());
      if (images_.empty()) throw Error(input + ": a folder with neither a recording nor images");
      return;
    }
    if (IsImageFile(path)) {
      images_.push_back(input);
      return;
    }
    video_.open(input);
    if (!video_.isOpened())
      throw Error(input + ": cannot be opened as an image, a video or a recording");
    const double fps = video_.get(cv::CAP_PROP_FPS);
    if (fps > 0.0 && fps < 1000.0) fps_ = fps;
  }

  bool is_recording() const { return recording_ != nullptr; }
  // Frames to expect, 0 when unknown (a video's count from its header is not trusted).
  int64_t total() const {
    if (recording_) return recording_->frame_count();
    return static_cast<int64_t>(images_.size());
  }
  const StereoRig& rig() const { return *rig_; }
  double fps() const { return fps_; }

  // The next frame's images (right empty unless a recording); false at the end.
  bool Next(cv::Mat* left, cv::Mat* right) {
    if (recording_) {
      StereoFrame frame;
      if (!recording_->ReadNext(&frame)) return false;
      *left = frame.left;
      *right = frame.right;
      return true;
    }
    if (!images_.empty()) {
      if (next_image_ >= images_.size()) return false;
      const std::string& file = images_[next_image_++];
      *left = cv::imread(file, cv::IMREAD_COLOR);
      if (left->empty()) throw Error(file + ": not a readable image");
      return true;
    }
    if (!video_.read(*left) || left->empty()) {
      if (frames_read_ == 0) throw Error(input_ + ": the video has no readable frame (corrupt?)");
      return false;
    }
    ++frames_read_;
    return true;
  }

 private:
  std::string input_;
  std::unique_ptr<RecordingReader> recording_;
  std::optional<StereoRig> rig_;
  std::vector<std::string> images_;
  size_t next_image_ = 0;
  cv::VideoCapture video_;
  int64_t frames_read_ = 0;
  double fps_ = 10.0;
};

void DrawLine(cv::Mat* image, const SeaSkyLine& line, double u0) {
  if (!line.found) {
    cv::putText(*image, "no horizon: " + line.reason, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
                cv::Scalar(0, 0, 255), 2);
    return;
  }
  const double slope = -std::tan(line.theta_deg * CV_PI / 180.0);  // v = vH - tan θH (u - u0)
  const double last = image->cols - 1;
  cv::line(*image, cv::Point2d(0, line.v_px - slope * u0),
           cv::Point2d(last, line.v_px + slope * (last - u0)), cv::Scalar(0, 0, 255), 2,
           cv::LINE_AA);
  char text[96];
  std::snprintf(text, sizeof(text), "theta %+.2f deg  v %.1f px  conf %.2f", line.theta_deg,
                line.v_px, line.confidence);
  cv::putText(*image, text, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 255), 2);
}

void RunHorizon(const HorizonArgs& args, const GlobalOptions& global) {
  HorizonInput input(args.input);
  const Side side = args.camera == "right" ? Side::kRight : Side::kLeft;
  std::ofstream csv(args.output);
  if (!csv) throw Error(args.output + ": cannot write the horizon file");
  csv << "frame,found,theta_deg,v_px,roll_deg,pitch_deg,confidence\n";
  const SeaSkyLineOptions options;
  std::optional<SeaSkyLineDetector> detectors[2];
  cv::VideoWriter overlay;
  ProgressBar bar(global, "horizon");
  int64_t frames = 0, found = 0;
  double detect_ms = 0.0;
  cv::Mat images[2];
  while (input.Next(&images[0], &images[1])) {
    if (input.is_recording() && side == Side::kRight) std::swap(images[0], images[1]);
    // The chosen camera first; with a recording the other one too, for the attitude.
    const Side sides[2] = {side, side == Side::kLeft ? Side::kRight : Side::kLeft};
    SeaSkyLine lines[2];
    for (int k = 0; k < (input.is_recording() ? 2 : 1); ++k) {
      if (!detectors[k]) {
        detectors[k].emplace(input.is_recording() ? input.rig().camera(sides[k]).intrinsics.u0
                                                  : (images[k].cols - 1) / 2.0);
      }
      const auto t0 = std::chrono::steady_clock::now();
      lines[k] = detectors[k]->Detect(images[k], options);
      if (k == 0)
        detect_ms +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
    }
    const SeaSkyLine& line = lines[0];
    std::string roll, pitch;
    if (input.is_recording()) {
      const SeaSkyLine& left = side == Side::kLeft ? lines[0] : lines[1];
      const SeaSkyLine& right = side == Side::kLeft ? lines[1] : lines[0];
      const AttitudeEstimate attitude = EstimateAttitude(input.rig(), left, right);
      if (attitude.valid) {
        char r[32], p[32];
        std::snprintf(r, sizeof(r), "%.4f", attitude.attitude.roll_deg);
        std::snprintf(p, sizeof(p), "%.4f", attitude.attitude.pitch_deg);
        roll = r;
        pitch = p;
      }
    }
    char row[160];
    if (line.found) {
      std::snprintf(row, sizeof(row), "%lld,1,%.4f,%.3f,%s,%s,%.3f\n",
                    static_cast<long long>(frames), line.theta_deg, line.v_px, roll.c_str(),
                    pitch.c_str(), line.confidence);
    } else {
      std::snprintf(row, sizeof(row), "%lld,0,,,%s,%s,0\n", static_cast<long long>(frames),
                    roll.c_str(), pitch.c_str());
    }
    csv << row;
    if (!args.overlay.empty()) {
      if (!overlay.isOpened()) {
        overlay.open(args.overlay, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), input.fps(),
                     images[0].size());
        if (!overlay.isOpened()) throw Error(args.overlay + ": cannot write the overlay video");
      }
      cv::Mat drawn = images[0].clone();
      DrawLine(&drawn, line, detectors[0]->u0());
      overlay.write(drawn);
    }
    found += line.found ? 1 : 0;
    ++frames;
    bar.Update(frames, input.total());
  }
  csv.flush();
  if (!csv) throw Error(args.output + ": write failed (disk full?)");
  const double ms = frames > 0 ? detect_ms / frames : 0.0;
  std::ostringstream text;
  text << "horizon of " << frames << " frames of " << args.input << " (" << args.camera << ") -> "
       << args.output << "\n"
       << "  found in " << found << " frames, " << ms << " ms per frame\n"
       << "  roll and pitch: "
       << (input.is_recording() ? "from both cameras' lines and the calibration"
                                : "none (no calibration)")
       << "\n";
  if (!args.overlay.empty()) text << "  overlay: " << args.overlay << "\n";
  Emit(global,
       {{"input", args.input},
        {"output", args.output},
        {"camera", args.camera},
        {"frames", frames},
        {"found", found},
        {"ms_per_frame", ms},
        {"attitude", input.is_recording()},
        {"overlay", args.overlay}},
       text.str());
}

}  // namespace

void AddHorizonCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<HorizonArgs>();
  CLI::App* sub = app.add_subcommand(
      "horizon",
      "Detect the sea-sky line in every frame: angle, row, roll and pitch to a CSV file");
  sub->add_option("input", args->input, "An image, a folder of images, a video or a recording")
      ->required();
  sub->add_option("-o,--output", args->output,
                  "CSV to write (frame,found,theta_deg,v_px,roll_deg,pitch_deg,confidence)");
  sub->add_option("--camera", args->camera, "Which camera of a recording: left or right")
      ->check(CLI::IsMember({"left", "right"}));
  sub->add_option("--overlay", args->overlay,
                  "Write a video of the frames with the line drawn (MP4)");
  sub->callback([args, &global] { RunHorizon(*args, global); });
}

}  // namespace lookout::cli
