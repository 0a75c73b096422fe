#include "core/pipeline/options_io.h"


#include "core/util/check.h"
#include "core/util/yaml_fields.h"

namespace lookout {
namespace {

template <typename Enum>
Enum ReadChoice(const YamlFields& f, const char* key, Enum fallback,
                std::initializer_list<std::pair<const char*, Enum>> choices) {
  if (!f.Has(key)) return fallback;
  const std::string name = f.String(key);
  std::string known;
  for (const auto& [text, value] : choices) {
    if (name == text) return value;
    known += std::string(known.empty() ? "" : ", ") + text;
  }
  f.Fail(key, "must be one of " + known + ", got '" + name + "'");
}

}  // namespace

MeasurementOptions ParseMeasurementOptions(const std::string& yaml_text, const std::string& label) {
  const YamlFields top(ParseYamlText(yaml_text, label), label, "");
  top.RejectUnknown({"channel", "strategy", "adjust_colors", "band_top_px", "band_bottom_px",
                     "min_height_m", "bound_by_sea", "smooth_within_deg", "smoothing", "salient",
                     "match", "tracking", "motion"});
  MeasurementOptions o;
  o.channel = ReadChoice(top, "channel", o.channel,
                         {{"red", DetectionChannel::kRed}, {"gray", DetectionChannel::kGray},
                          {"gray_equalized", DetectionChannel::kGrayEqualized}});
  o.strategy = ReadChoice(top, "strategy", o.strategy,
                          {{"raw_to_raw", MatchStrategy::kRawToRaw},
                           {"filtered_to_raw", MatchStrategy::kFilteredToRaw},
                           {"filtered_to_filtered", MatchStrategy::kFilteredToFiltered}});
  o.adjust_colors = ReadChoice(top, "adjust_colors", o.adjust_colors, {{"true", true}, {"false", false}});
  o.band_top_px = top.Int("band_top_px", o.band_top_px, -1000000, 1000000);
  o.band_bottom_px = top.Int("band_bottom_px", o.band_bottom_px, -1000000, 1000000);
  o.min_height_m = top.Double("min_height_m", o.min_height_m);
  o.smooth_within_deg = top.Double("smooth_within_deg", o.smooth_within_deg);
  o.bound_by_sea = ReadChoice(top, "bound_by_sea", o.bound_by_sea, {{"true", true}, {"false", false}});

  const YamlFields sm = top.MapOrEmpty("smoothing");
  sm.RejectUnknown({"method", "gaussian_passes", "bilateral_diameter_px", "bilateral_sigma_color",
                    "bilateral_sigma_space"});
  SmoothingOptions& s = o.smoothing;
  s.method = ReadChoice(sm, "method", s.method,
                        {{"none", Smoothing::kNone}, {"gaussian3", Smoothing::kGaussian3},
                         {"multiscale_gaussian", Smoothing::kMultiScaleGaussian},
                         {"median7", Smoothing::kMedian7}, {"bilateral", Smoothing::kBilateral}});
  s.gaussian_passes = sm.Int("gaussian_passes", s.gaussian_passes, -1000000, 1000000);
  s.bilateral_diameter_px = sm.Int("bilateral_diameter_px", s.bilateral_diameter_px, -1000000, 1000000);
  s.bilateral_sigma_color = sm.Double("bilateral_sigma_color", s.bilateral_sigma_color);
  s.bilateral_sigma_space = sm.Double("bilateral_sigma_space", s.bilateral_sigma_space);

  const YamlFields sa = top.MapOrEmpty("salient");
  sa.RejectUnknown({"window_px", "min_area", "row_step"});
  o.salient.window_px = sa.Int("window_px", o.salient.window_px, -1000000, 1000000);
  o.salient.min_area = sa.Double("min_area", o.salient.min_area);
  o.salient.row_step = sa.Int("row_step", o.salient.row_step, -1000000, 1000000);

  const YamlFields ma = top.MapOrEmpty("match");
  ma.RejectUnknown({"window_px", "min_range_m", "max_range_m", "reverse_tolerance_px",
                    "ambiguity_ratio", "min_curvature", "max_relative_ssd", "max_saturated_share",
                    "min_row_support", "subpixel"});
  MatchOptions& m = o.match;
  m.window_px = ma.Int("window_px", m.window_px, -1000000, 1000000);
  m.min_range_m = ma.Double("min_range_m", m.min_range_m);
  m.max_range_m = ma.Double("max_range_m", m.max_range_m);
  m.reverse_tolerance_px = ma.Double("reverse_tolerance_px", m.reverse_tolerance_px);
  m.ambiguity_ratio = ma.Double("ambiguity_ratio", m.ambiguity_ratio);
  m.min_curvature = ma.Double("min_curvature", m.min_curvature);
  m.max_relative_ssd = ma.Double("max_relative_ssd", m.max_relative_ssd);
  m.max_saturated_share = ma.Double("max_saturated_share", m.max_saturated_share);
  m.min_row_support = ma.Int("min_row_support", m.min_row_support, -1000000, 1000000);
  m.subpixel = ReadChoice(ma, "subpixel", m.subpixel,
                          {{"none", SubpixelMethod::kNone}, {"parabola", SubpixelMethod::kParabola},
                           {"parabola_gradient", SubpixelMethod::kParabolaGradient}});
  // The ranges live in the stages' Check(); name the file in their message.
  try {
    o.Check();
  } catch (const Error& e) {
    throw Error(label + ": " + e.what());
  }
  return o;
}

MeasurementOptions LoadMeasurementOptions(const std::string& path) {
  return ParseMeasurementOptions(ReadTextFile(path, "options file"), path);
}

PipelineOptions ParsePipelineOptions(const std::string& yaml_text, const std::string& label) {
  PipelineOptions o;
  o.measurement = ParseMeasurementOptions(yaml_text, label);
  o.tracking = ParseParameters(TrackerParameters(), yaml_text, label, TrackerOptions{}, "tracking");
  o.motion = ParseParameters(MotionParameters(), yaml_text, label, MotionOptions{}, "motion");
  return o;
}

PipelineOptions LoadPipelineOptions(const std::string& path) {
  return ParsePipelineOptions(ReadTextFile(path, "options file"), path);
}

}  // namespace lookout
