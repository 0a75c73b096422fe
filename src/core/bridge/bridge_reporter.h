#pragma once

#include "core/alert/alert_manager.h"
#include "core/alert/alert_sentences.h"
#include "core/nav/nmea_data.h"
#include "core/nav/target_sentences.h"
#include "core/track/target.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lookout {

struct BridgeReportOptions {
  double target_interval_s = 1.0;       // TTM per target (radar practice: once per scan), 0.1..60
  double alert_list_interval_s = 30.0;  // ALC, the cyclic alert list, 1..600
  double heartbeat_interval_s = 60.0;   // HBT, 1..600
  bool alerts = true;                   // ALF at every change, ALC and HBT
  // A target's vector (course, speed, CPA, TCPA) goes out, with status T, once the filter
  // knows its velocity this well (s.d. of the velocity, from the track's covariance) and, for
  // a target making way (3 kn or more), its course; before, status Q (acquiring) without a
  // vector: better none than a confident wrong one.
  double max_velocity_sd_kn = 1.0;
  double max_course_sd_deg = 10.0;
  std::string talker = "RA";
  std::string manufacturer = "LKO";  // with the proprietary alert identifiers
  void Check() const;
};

// What own ship tells the target sentences: with a valid heading bearings and courses go out
// true, else relative to the heading (R).
struct OwnShipFix {
  std::optional<double> heading_deg;  // true, valid (not stale)
  std::optional<double> utc_s;        // seconds of the UTC day at the frame
};

// Lookout's targets and alerts as sentences for the bridge, the way radar_pi gives ARPA
// targets to OpenCPN (GUIDE §10): a TTM per target every target_interval_s, status Q while
// acquiring and T while tracking (lost targets keep T on their coasted estimate), and one L
// with distance 0 when a target is dropped; numbers are the target numbers, stable for a
// target's life; names "CAMnn"; a vector only once its uncertainty is below the options' bounds.
// ALF for every alert change, ALC and HBT cyclically. Driven by the frames' clock.
class BridgeReporter {
 public:
  explicit BridgeReporter(BridgeReportOptions options = {});
  std::vector<std::string> Update(double time_s, const std::vector<Target>& targets,
                                  const std::vector<AlertChange>& alert_changes,
                                  const std::vector<Alert>& alerts, const OwnShipFix& own);
  void Reset();

 private:
  BridgeReportOptions options_;
  std::map<int, double> last_sent_s_;  // by target number, alive last frame
  double last_alert_list_s_ = -1e9, last_heartbeat_s_ = -1e9;
  int alc_sequence_ = 0, hbt_sequence_ = 0;
};

// Whether a target's vector is known well enough to be shown or sent (see BridgeReportOptions).
bool VectorSettled(const Target& target, double max_velocity_sd_kn, double max_course_sd_deg);

// The TTM fields of one target (exposed for tests); `vector_valid`: its course and speed are
// known well enough to be sent.
TtmData TargetTtm(const Target& target, const OwnShipFix& own, bool vector_valid);

}  // namespace lookout
