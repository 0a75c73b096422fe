#include "gui/calibration/calibration_inputs.h"

#include "core/io/recording.h"
#include "core/util/check.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

namespace lookout::gui {
namespace fs = std::filesystem;
namespace {

bool IsImageFile(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff" || ext == ".ppm" || ext == ".pgm";
}

}  // namespace

std::vector<std::string> ListCameraImages(const std::string& folder, Side side) {
  std::error_code ec;
  LOOKOUT_CHECK(fs::is_directory(folder, ec)) << folder << ": not a folder of images";
  std::vector<std::string> all, mine;
  const std::string prefix = SideName(side);
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file() || !IsImageFile(entry.path())) continue;
    all.push_back(entry.path().string());
    if (entry.path().filename().string().rfind(prefix, 0) == 0)
      mine.push_back(entry.path().string());
  }
  std::vector<std::string>& chosen = mine.empty() ? all : mine;
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

LabelledImages ReadImages(const std::vector<std::string>& paths) {
  LabelledImages out;
  for (const std::string& path : paths) {
    cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    LOOKOUT_CHECK(!image.empty()) << path << ": not an image OpenCV can read";
    out.labels.push_back(fs::path(path).filename().string());
    out.images.push_back(image);
  }
  return out;
}

std::array<LabelledImages, 2> ReadRecordingViews(const std::string& dir, int first, int step,
                                                 int max_views) {
  LOOKOUT_CHECK(step >= 1 && max_views >= 1 && first >= 0) << "bad frame selection";
  RecordingReader reader(dir);
  std::array<LabelledImages, 2> out;
  for (int64_t i = first;
       i < reader.frame_count() && static_cast<int>(out[0].images.size()) < max_views; i += step) {
    const StereoFrame frame = reader.Read(i);
    for (int side = 0; side < 2; ++side) {
      out[side].labels.push_back("frame " + std::to_string(i));
      out[side].images.push_back(side == 0 ? frame.left : frame.right);
    }
  }
  return out;
}

std::array<cv::Mat, 2> ReadRecordingFrame(const std::string& dir, int index) {
  RecordingReader reader(dir);
  LOOKOUT_CHECK(index >= 0 && index < reader.frame_count())
      << dir << ": frame " << index << " does not exist (the recording has " << reader.frame_count()
      << " frames)";
  const StereoFrame frame = reader.Read(index);
  return {frame.left, frame.right};
}

}  // namespace lookout::gui
