#include "core/fusion/fusion_options.h"

#include "core/util/check.h"

namespace lookout {

const ParameterTable<FusionOptions>& FusionParameters() {
  using O = FusionOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Bool("enabled", "Associate camera targets with AIS targets",
                [](O& o) -> bool& { return o.enabled; })
          .Double("ais_position_sd_m", "AIS and own GNSS position error, s.d. per axis", "m", 0,
                  200, [](O& o) -> double& { return o.ais_position_sd_m; })
          .Double("ais_latency_s", "AIS reports arrive up to this long after their fix", "s", 0, 10,
                  [](O& o) -> double& { return o.ais_latency_s; })
          .Double("heading_sd_deg", "Own heading error, s.d.", "deg", 0, 5,
                  [](O& o) -> double& { return o.heading_sd_deg; })
          .Double("range_bias_share", "Camera range bias beyond the track's s.d., share of range",
                  "", 0, 0.3, [](O& o) -> double& { return o.range_bias_share; })
          .Double("assumed_length_m", "Length of an AIS ship that sent no dimensions", "m", 0, 500,
                  [](O& o) -> double& { return o.assumed_length_m; })
          .Double("sog_sd_kn", "AIS SOG and own velocity error, s.d.", "kn", 0, 5,
                  [](O& o) -> double& { return o.sog_sd_kn; })
          .Double("cog_sd_deg", "AIS COG error, s.d.", "deg", 0, 30,
                  [](O& o) -> double& { return o.cog_sd_deg; })
          .Double("gate_chi2", "Gate: squared Mahalanobis distance of position (and vector)", "", 1,
                  100, [](O& o) -> double& { return o.gate_chi2; })
          .Double("settled_course_sd_deg", "Camera vector checked once its course s.d. is below",
                  "deg", 1, 90, [](O& o) -> double& { return o.settled_course_sd_deg; })
          .Double("settled_speed_sd_kn", "... and its speed s.d. below", "kn", 0.1, 10,
                  [](O& o) -> double& { return o.settled_speed_sd_kn; })
          .Double("associate_after_s", "Associated after this long as the best pair in the gate",
                  "s", 0, 60, [](O& o) -> double& { return o.associate_after_s; })
          .Double("dissociate_after_s", "Dissociated after this long out of the gate", "s", 0, 120,
                  [](O& o) -> double& { return o.dissociate_after_s; })
          .Double("keep_factor", "Cost factor of an associated pair against rivals", "", 0.01, 1,
                  [](O& o) -> double& { return o.keep_factor; })
          .Double("ambiguity_margin", "A rival contact this close in cost makes the pair ambiguous",
                  "", 0, 50, [](O& o) -> double& { return o.ambiguity_margin; });
  return table;
}

void FusionOptions::Check() const { CheckParameters(FusionParameters(), *this, "fusion."); }

}  // namespace lookout
