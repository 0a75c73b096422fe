#pragma once

#include "core/alert/alert_manager.h"
#include "core/alert/alert_sentences.h"
#include "core/fusion/target_identity.h"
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
  // A target's vector (course, speed, CPA, TCPA) goes out, with status T, once it is valid
  // (Target::vector_valid: the tracker's rule and bounds, TrackerOptions::vector_*); before,
  // status Q (acquiring) without a vector: better none than a confident wrong one.
  // $--TLL (the target's latitude and longitude) beside each TTM while own position and
  // heading are valid. Off by default: OpenCPN lets a TLL overwrite the TTM's course and speed
  // with none (issue 18 item 9).
  bool tll = false;
  std::string talker = "RA";
  std::string manufacturer = "LKO";  // with the proprietary alert identifiers
  void Check() const;
};

// What own ship tells the target sentences: with a valid heading bearings and courses go out
// true, else relative to the heading (R).
struct OwnShipFix {
  std::optional<double> heading_deg;  // true, valid (not stale)
  std::optional<double> utc_s;        // seconds of the UTC day at the frame
  std::optional<LatLon> position;     // valid (not stale): targets' TLL positions from it
};

// Lookout's targets and alerts as sentences for the bridge, the way radar_pi gives ARPA
// targets to OpenCPN (GUIDE §10): a TTM per target every target_interval_s, status Q while
// acquiring and T while tracking (lost targets keep T on their coasted estimate), and one L
// with distance 0 when a target is dropped; numbers are the target numbers, stable for a
// target's life; names "CAMnn", or a fused target's AIS name (its MMSI until the name came);
// a vector only once its uncertainty is below the options' bounds. With `tll`, a TLL each time.
// ALF for every alert change, ALC and HBT cyclically. Driven by the frames' clock.
class BridgeReporter {
 public:
  explicit BridgeReporter(BridgeReportOptions options = {});
  std::vector<std::string> Update(double time_s, const std::vector<Target>& targets,
                                  const std::vector<AlertChange>& alert_changes,
                                  const std::vector<Alert>& alerts, const OwnShipFix& own,
                                  const std::vector<TargetIdentity>& identities = {});
  void Reset();

 private:
  BridgeReportOptions options_;
  std::map<int, double> last_sent_s_;     // by target number, alive last frame
  std::map<int, std::string> last_name_;  // the name last sent, for the dropped target's L
  double last_alert_list_s_ = -1e9, last_heartbeat_s_ = -1e9;
  int alc_sequence_ = 0, hbt_sequence_ = 0;
};

// The TTM fields of one target (exposed for tests); `vector_valid`: its course and speed are
// known well enough to be sent; `name` empty: "CAMnn".
TtmData TargetTtm(const Target& target, const OwnShipFix& own, bool vector_valid,
                  const std::string& name = {});

// The name a target goes out under: a fused target's AIS name (its MMSI while the name has not
// arrived), else "CAMnn".
std::string BridgeTargetName(int id, const TargetIdentity* identity);

}  // namespace lookout
