#include "core/pipeline/measurement.h"

namespace lookout {

const ParameterTable<MeasurementOptions>& MeasurementParameters() {
  using O = MeasurementOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Choice("channel",
                  "Image channel for detection: red (ch. 3.2), grey Eq. (8-1), or equalised grey",
                  {"red", "gray", "gray_equalized"},
                  [](O& o) -> DetectionChannel& { return o.channel; })
          .Choice("strategy", "Matching strategy of ch. 8.3 (which images are filtered)",
                  {"raw_to_raw", "filtered_to_raw", "filtered_to_filtered"},
                  [](O& o) -> MatchStrategy& { return o.strategy; })
          .Bool("adjust_colors", "Adjust the right image's colours to the left's, Eq. (3-1)",
                [](O& o) -> bool& { return o.adjust_colors; })
          .Int("band_top_px", "First rectified row searched", "px", 0, 100000,
               [](O& o) -> int& { return o.band_top_px; })
          .Int("band_bottom_px", "Row below the last one searched (-1: the bottom)", "px", -1,
               100000, [](O& o) -> int& { return o.band_bottom_px; })
          .Double("min_height_m", "Points lower than this above the sea are dropped as clutter",
                  "m", -10, 50, [](O& o) -> double& { return o.min_height_m; })
          .Bool("bound_by_sea", "Use the sea behind each point to bound its disparity",
                [](O& o) -> bool& { return o.bound_by_sea; })
          .Double("smooth_within_deg",
                  "Smooth only within this angle of the sea-sky line (0: everywhere)", "deg", 0, 90,
                  [](O& o) -> double& { return o.smooth_within_deg; })
          .Nest("smoothing.", SmoothingParameters(),
                [](O& o) -> SmoothingOptions& { return o.smoothing; })
          .Nest("salient.", SalientParameters(), [](O& o) -> SalientOptions& { return o.salient; })
          .Nest("match.", MatchParameters(), [](O& o) -> MatchOptions& { return o.match; });
  return table;
}

}  // namespace lookout
