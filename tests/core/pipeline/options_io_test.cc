// Options files: the measurement's keys from MeasurementParameters() at the top level, beside
// the tracking: and motion: sections; messages name the file, line and key.
#include "core/pipeline/options_io.h"

#include "core/util/check.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParsePipelineOptions(yaml, "o.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(PipelineOptionsFile, ReadsEveryMeasurementKeyBesideTheSections) {
  const PipelineOptions o = ParsePipelineOptions(
      "channel: gray_equalized\nstrategy: filtered_to_raw\nadjust_colors: false\n"
      "band_top_px: 10\nband_bottom_px: 400\nmin_height_m: 2.5\nbound_by_sea: false\n"
      "smooth_within_deg: 4\n"
      "smoothing: {method: median7, gaussian_passes: 3, bilateral_diameter_px: 7,"
      " bilateral_sigma_color: 20, bilateral_sigma_space: 2}\n"
      "salient: {window_px: 21, min_area: 40, row_step: 2}\n"
      "match: {window_px: 9, min_range_m: 200, max_range_m: 9000, reverse_tolerance_px: 0.5,"
      " ambiguity_ratio: 0.4, min_curvature: 3, max_relative_ssd: 0.2, max_saturated_share: 0.1,"
      " subpixel: parabola, min_row_support: 3}\n"
      "tracking: {confirm_hits: 4}\nmotion: {hold_s: 2}\n",
      "o.yaml");
  const MeasurementOptions& m = o.measurement;
  EXPECT_EQ(m.channel, DetectionChannel::kGrayEqualized);
  EXPECT_EQ(m.strategy, MatchStrategy::kFilteredToRaw);
  EXPECT_FALSE(m.adjust_colors);
  EXPECT_EQ(m.band_top_px, 10);
  EXPECT_EQ(m.band_bottom_px, 400);
  EXPECT_EQ(m.min_height_m, 2.5);
  EXPECT_FALSE(m.bound_by_sea);
  EXPECT_EQ(m.smooth_within_deg, 4);
  EXPECT_EQ(m.smoothing.method, Smoothing::kMedian7);
  EXPECT_EQ(m.smoothing.gaussian_passes, 3);
  EXPECT_EQ(m.smoothing.bilateral_diameter_px, 7);
  EXPECT_EQ(m.smoothing.bilateral_sigma_color, 20);
  EXPECT_EQ(m.smoothing.bilateral_sigma_space, 2);
  EXPECT_EQ(m.salient.window_px, 21);
  EXPECT_EQ(m.salient.min_area, 40);
  EXPECT_EQ(m.salient.row_step, 2);
  EXPECT_EQ(m.match.window_px, 9);
  EXPECT_EQ(m.match.min_range_m, 200);
  EXPECT_EQ(m.match.max_range_m, 9000);
  EXPECT_EQ(m.match.reverse_tolerance_px, 0.5);
  EXPECT_EQ(m.match.ambiguity_ratio, 0.4);
  EXPECT_EQ(m.match.min_curvature, 3);
  EXPECT_EQ(m.match.max_relative_ssd, 0.2);
  EXPECT_EQ(m.match.max_saturated_share, 0.1);
  EXPECT_EQ(m.match.subpixel, SubpixelMethod::kParabola);
  EXPECT_EQ(m.match.min_row_support, 3);
  EXPECT_EQ(o.tracking.confirm_hits, 4);
  EXPECT_EQ(o.motion.hold_s, 2);
}

TEST(PipelineOptionsFile, NamesTheFileLineAndKey) {
  EXPECT_NE(ErrorOf("min_height_m: 1\nmatch:\n  window_px: 41\n").find("o.yaml:3: match.window_px"),
            std::string::npos)
      << ErrorOf("min_height_m: 1\nmatch:\n  window_px: 41\n");
  EXPECT_NE(ErrorOf("match: {windw_px: 7}\n").find("match.windw_px: unknown key"),
            std::string::npos)
      << ErrorOf("match: {windw_px: 7}\n");
  EXPECT_NE(ErrorOf("channel: blue\n").find("o.yaml:1: channel"), std::string::npos)
      << ErrorOf("channel: blue\n");
  // An even window is within the range but not valid: the stage's Check() says so.
  EXPECT_NE(ErrorOf("match: {window_px: 8}\n").find("o.yaml: match.window_px"), std::string::npos)
      << ErrorOf("match: {window_px: 8}\n");
  EXPECT_NE(ErrorOf("tracking: {confirm_hits: 0}\n").find("o.yaml:1: tracking.confirm_hits"),
            std::string::npos);
}

TEST(PipelineOptionsFile, FormatsWhatItReads) {
  MeasurementOptions m;
  m.match.window_px = 11;
  m.smoothing.method = Smoothing::kGaussian3;
  const std::string text = FormatParameters(MeasurementParameters(), m);
  const PipelineOptions back = ParsePipelineOptions(text, "formatted");
  EXPECT_EQ(back.measurement.match.window_px, 11);
  EXPECT_EQ(back.measurement.smoothing.method, Smoothing::kGaussian3);
}

}  // namespace
}  // namespace lookout
