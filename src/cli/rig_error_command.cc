#include "cli/command.h"
#include "core/geometry/error_model.h"
#include "core/util/check.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace lookout::cli {
namespace {

constexpr double kMetresPerNauticalMile = 1852.0;

struct RigErrorArgs {
  StereoErrorModel model;
  std::vector<double> ranges_m;
};

// 250 m out to 5 km, with 1 and 2 nautical miles (the dissertation's detection range, ch. 4.4).
const std::vector<double>& DefaultRangesM() {
  static const std::vector<double> ranges{250, 500, 1000, 1852, 2000, 3000, 3704, 5000};
  return ranges;
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

void RunRigError(const RigErrorArgs& args, const GlobalOptions& global) {
  const StereoErrorModel& model = args.model;
  CheckNamingFlags([&model] { model.Check(); });
  const std::vector<double>& ranges_m = args.ranges_m.empty() ? DefaultRangesM() : args.ranges_m;
  for (double range_m : ranges_m) {
    LOOKOUT_CHECK(std::isfinite(range_m) && range_m > 0.0)
        << "--range-m: must be a positive range in metres (got " << range_m << ")";
  }

  const double epsilon = model.Epsilon();
  const double at_1_percent_m = model.RangeAtPercent(1.0);
  const double at_5_percent_m = model.RangeAtPercent(5.0);
  const double unbounded_beyond_m = model.UnboundedBeyondM();

  std::ostringstream text;
  text << "Range error from matching alone, on the rig's axis (Eq. 4-7, 4-8)\n"
       << "  baseline " << model.baseline_m << " m, horizontal view " << model.hfov_deg << " deg, "
       << model.width_px << " px, matching error " << model.match_error_px << " px: epsilon "
       << Format("%.4e", epsilon) << "\n\n";
  char row[160];
  std::snprintf(row, sizeof(row), "  %10s %9s %12s %12s %9s\n", "range_m", "range_nmi", "+delta_m",
                "-delta_m", "error_%");
  text << row;
  nlohmann::json rows = nlohmann::json::array();
  for (double range_m : ranges_m) {
    const double error_m = model.RangeErrorM(range_m);
    const double minus_m = model.RangeErrorMinusDeltaM(range_m);
    const double percent = model.RangeErrorPercent(range_m);
    const bool bounded = std::isfinite(error_m);
    std::snprintf(row, sizeof(row), "  %10.0f %9.2f %12s %12.3f %9s\n", range_m,
                  range_m / kMetresPerNauticalMile,
                  bounded ? Format("%+.3f", error_m).c_str() : "unbounded", minus_m,
                  bounded ? Format("%.3f", percent).c_str() : "unbounded");
    text << row;
    nlohmann::json entry{{"range_m", range_m},
                         {"error_m", nullptr},
                         {"error_minus_delta_m", minus_m},
                         {"error_percent", nullptr},
                         {"bounded", bounded}};
    if (bounded) {
      entry["error_m"] = error_m;
      entry["error_percent"] = percent;
    }
    rows.push_back(entry);
  }
  text << "\n  error reaches  1 % at " << Format("%.1f", at_1_percent_m) << " m ("
       << Format("%.2f", at_1_percent_m / kMetresPerNauticalMile) << " nmi)\n"
       << "  error reaches  5 % at " << Format("%.1f", at_5_percent_m) << " m ("
       << Format("%.2f", at_5_percent_m / kMetresPerNauticalMile) << " nmi)\n"
       << "  unbounded beyond " << Format("%.0f", unbounded_beyond_m)
       << " m (L_B / epsilon: the +delta match can put the target at infinity)\n"
       << "  +delta over-reads the range (the larger error), -delta under-reads it\n";

  Emit(global,
       {{"baseline_m", model.baseline_m},
        {"hfov_deg", model.hfov_deg},
        {"width_px", model.width_px},
        {"match_error_px", model.match_error_px},
        {"epsilon", epsilon},
        {"ranges", rows},
        {"range_at_1_percent_m", at_1_percent_m},
        {"range_at_5_percent_m", at_5_percent_m},
        {"unbounded_beyond_m", unbounded_beyond_m}},
       text.str());
}

}  // namespace

void AddRigErrorCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RigErrorArgs>();
  CLI::App* sub = app.add_subcommand(
      "rig-error",
      "Expected range error of a stereo rig from its matching error (Eq. 4-7, 4-8), and the "
      "ranges where it reaches 1 % and 5 %");
  sub->add_option("--baseline-m", args->model.baseline_m, "Baseline L_B between the cameras, m")
      ->required();
  sub->add_option("--hfov-deg", args->model.hfov_deg, "Horizontal angle of view, degrees")
      ->required();
  sub->add_option("--width-px", args->model.width_px, "Image width N, pixels")->required();
  sub->add_option("--match-error-px", args->model.match_error_px,
                  "Matching error delta, pixels (sub-pixel matching with low-pass: 0.1)")
      ->required();
  sub->add_option("--range-m", args->ranges_m,
                  "Ranges to report, m (default 250 500 1000 1852 2000 3000 3704 5000)");
  sub->callback([args, &global] { RunRigError(*args, global); });
}

}  // namespace lookout::cli
