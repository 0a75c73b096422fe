#pragma once

#include "core/nav/nmea_data.h"
#include "core/nav/nmea_decode.h"
#include "core/util/parameters.h"

#include <deque>
#include <limits>
#include <optional>
#include <string>

namespace lookout {

struct OwnShipOptions {
  // A quantity is stale when its nearest sample is older than this (issue 18's defaults).
  double heading_stale_s = 2.0;   // 0.1..600
  double position_stale_s = 5.0;  // 0.1..600
  double velocity_stale_s = 5.0;  // COG and SOG, 0.1..600
  double rot_stale_s = 2.0;       // 0.1..600
  // COG stands in for the heading only above this speed: below it COG wanders.
  double cog_heading_min_sog_kn = 3.0;  // 0..50
  void Check() const;
};

// Keys, descriptions, units and ranges of OwnShipOptions (GUIDE §2).
const ParameterTable<OwnShipOptions>& OwnShipParameters();

// Where the heading comes from, in order of priority: a true heading (HDT, THS, OSD: a gyro or
// a satellite compass), a magnetic compass (HDG with variation), the course over ground.
enum class HeadingKind { kTrue, kMagnetic, kCourse };

// One own-ship quantity at a time asked for: its value, the sentence it came from and how far
// in time the nearest sample is.
template <typename T>
struct NavValue {
  std::optional<T> value;  // empty: no sample yet
  std::string source;      // the sentence's address, "HEHDT"; "GPRMC COG" for a COG heading
  double age_s = std::numeric_limits<double>::infinity();
  bool stale = true;  // age beyond its limit, or no sample
  bool valid() const { return value.has_value() && !stale; }
};

// The own ship at one time (a frame's capture time). Angles true, in 0..360.
struct OwnShipSnapshot {
  double time_s = 0.0;
  NavValue<LatLon> position;
  NavValue<double> cog_deg;
  NavValue<double> sog_kn;
  NavValue<double> heading_deg;
  std::optional<HeadingKind> heading_kind;
  NavValue<double> rot_deg_per_min;  // from ROT sentences
  NavValue<double> utc_s;            // UTC seconds of the day, carried on by the steady clock
};

// Own-ship state from whatever sentences arrive: each quantity keeps its recent samples with
// their receive times, so a frame's capture time between two samples interpolates and one after
// the last extrapolates (heading by the rate of turn, or by the last two headings; position by
// COG and SOG), never further than the quantity's stale limit. Data the sentence marks invalid
// (RMC status V, GGA quality 0, THS mode V, ROT status V, ...) is not used.
class OwnShipState {
 public:
  explicit OwnShipState(const OwnShipOptions& options = {});

  // A decoded sentence from `source` ("GPRMC") received at `receive_time_s` (steady seconds).
  void Add(const NmeaData& data, const std::string& source, double receive_time_s);
  void Add(const NmeaDecoded& sentence, double receive_time_s);
  OwnShipSnapshot At(double time_s) const;
  void Reset();

  template <typename V>
  struct Sample {
    double time_s = 0.0;
    V value{};
    std::string source;
  };
  // Recent samples of one quantity, oldest first.
  template <typename V>
  using History = std::deque<Sample<V>>;

 private:
  void AddHeading(HeadingKind kind, double time_s, double heading_deg, const std::string& source);
  void AddVelocity(double time_s, std::optional<double> cog_deg, std::optional<double> sog_kn,
                   const std::string& source);
  NavValue<double> HeadingAt(HeadingKind kind, double time_s, double rate_deg_per_s) const;

  OwnShipOptions options_;
  History<LatLon> position_;
  History<double> cog_deg_;
  History<double> sog_kn_;
  History<double> heading_deg_[3];  // by HeadingKind
  History<double> rot_deg_per_min_;
  History<double> utc_s_;
  std::optional<double> variation_deg_;  // from RMC, for HDG sentences without one
};

}  // namespace lookout
