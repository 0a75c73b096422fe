#pragma once

#include "core/nav/ais.h"
#include "core/nav/nmea_data.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lookout {

struct AisTargetOptions {
  // A lost target stays in the table (and on the display, as lost) this long before it is
  // removed: 400 s, as IEC 62388-conformant plotters keep the lost symbol (OpenCPN: 10 min).
  double remove_lost_after_s = 400.0;  // 0..3600
  void Check() const;
};

// How long a station may stay silent before its target is lost: IEC 62388's lost-target
// times, which are about six of ITU-R M.1371-5's nominal reporting intervals (Table 1; class B
// "CS" of IEC 62287-1) and at least 30 s. Class A: at anchor or moored at up to 3 kn 1080 s
// (reports every 3 min); up to 14 kn 60 s (10 s); up to 23 kn 36 s (6 s); faster 30 s (2 s).
// Class B: up to 2 kn 1080 s (3 min); faster 180 s (30 s). An unknown speed counts as moving
// under 14 kn (class A) or over 2 kn (class B), which gives the shorter limit.
double AisLostAfterS(bool class_b, std::optional<double> sog_kn, std::optional<int> nav_status);

// One AIS station at a time asked for: its static data, its last position report and that
// report dead-reckoned to the time along COG at SOG (a straight line on the ellipsoid).
struct AisTarget {
  uint32_t mmsi = 0;
  bool class_b = false;
  std::string name;      // empty until static data (message 5, 19 or 24 A) arrives
  std::string callsign;  // message 5 or 24 B
  std::optional<int> ship_type;
  std::optional<AisDimensions> dimensions;  // from the station's reference point
  std::optional<int> nav_status;            // class A
  LatLon reported_position;                 // of the last report, at its receive time
  double report_time_s = 0.0;               // receive time of the last report
  LatLon position;                          // dead-reckoned to the time asked for
  std::optional<double> sog_kn;
  std::optional<double> cog_deg;      // true
  std::optional<double> heading_deg;  // true
  std::optional<double> rot_deg_per_min;
  double age_s = 0.0;         // since the last report's reception
  double lost_after_s = 0.0;  // AisLostAfterS for this station
  bool lost = false;          // no report for lost_after_s
};

// What the table was given, for the input's status line.
struct AisTableStatus {
  long position_reports = 0;   // used
  long static_reports = 0;     // used
  long own_ship = 0;           // !AIVDO (and !AIVDM of own MMSI, once a VDO named it): ignored
  long no_position = 0;        // reports without a position ("not available"): not used
  long rejected = 0;           // NaN or out-of-range fields, or an invalid MMSI: ignored
  std::string last_rejection;  // which MMSI, which field
};

// The AIS picture (issue 18 item 8): per MMSI the latest position report with its receive
// time and the static data, dead-reckoned to any later time, lost and then removed by the
// class-appropriate times above. Own ship's messages (!AIVDO) are not targets and are ignored.
// Not thread-safe; one per navigation stream.
class AisTargetTable {
 public:
  explicit AisTargetTable(const AisTargetOptions& options = {});

  // A complete message received at `receive_time_s` (the frames' clock). Returns whether it
  // changed the table; a message with a bad field is counted and ignored as a whole.
  bool Add(const AisMessage& message, double receive_time_s);
  // Every station with a position, dead-reckoned to `time_s`, by MMSI; removed stations not.
  std::vector<AisTarget> At(double time_s) const;
  const AisTableStatus& status() const { return status_; }
  void Reset();

 private:
  struct Station {
    AisTarget target;  // position fields as reported
    bool has_position = false;
  };
  bool Reject(uint32_t mmsi, const std::string& why);
  bool AddPosition(uint32_t mmsi, const AisPositionReport& report, double time_s);
  bool AddStatic(uint32_t mmsi, int type, const AisStaticData& data);

  AisTargetOptions options_;
  std::map<uint32_t, Station> stations_;
  std::optional<uint32_t> own_mmsi_;  // from !AIVDO
  AisTableStatus status_;
};

}  // namespace lookout
