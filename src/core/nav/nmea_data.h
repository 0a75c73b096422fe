#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <variant>

namespace lookout {

// The typed contents of the NMEA 0183 sentences Lookout reads and writes (IEC 61162-1).
// Fields a sentence may leave empty are optional; units are in the names. Angles are degrees
// in 0..360, true unless named magnetic; east and starboard positive.

struct LatLon {
  double lat_deg = 0.0;  // north positive
  double lon_deg = 0.0;  // east positive
};

// UTC time of day, hhmmss.ss.
struct UtcTime {
  int hour = 0;
  int minute = 0;
  double second = 0.0;
  double SecondsOfDay() const { return hour * 3600.0 + minute * 60.0 + second; }
};
// hh:mm:ss from seconds of the day (wrapped into 0..86400).
inline UtcTime UtcTimeFromSecondsOfDay(double seconds) {
  double s = std::fmod(seconds, 86400.0);
  if (s < 0.0) s += 86400.0;
  UtcTime t;
  t.hour = static_cast<int>(s / 3600.0);
  t.minute = static_cast<int>((s - t.hour * 3600.0) / 60.0);
  t.second = s - t.hour * 3600.0 - t.minute * 60.0;
  return t;
}

struct UtcDate {
  int year = 0;  // four digits (RMC's two-digit year taken as 20yy)
  int month = 0;
  int day = 0;
};

// RMC, recommended minimum: position, COG and SOG from a position fixing system.
struct RmcData {
  bool valid = false;  // status A, and mode indicator not N
  std::optional<UtcTime> utc;
  std::optional<LatLon> position;
  std::optional<double> sog_kn;
  std::optional<double> cog_deg;
  std::optional<UtcDate> date;
  std::optional<double> magnetic_variation_deg;  // east positive
  char mode = 0;  // FAA mode indicator A, D, E, F, M, P, R, S, N; 0 when absent
};

// GGA, fix data.
struct GgaData {
  bool valid = false;  // quality indicator not 0
  std::optional<UtcTime> utc;
  std::optional<LatLon> position;
  int quality = 0;  // 0 invalid, 1 GPS, 2 DGPS, 4 RTK, 5 float RTK, 6 dead reckoning, ...
  std::optional<int> satellites;
  std::optional<double> hdop;
  std::optional<double> altitude_m;  // antenna, above mean sea level
};

// GLL, geographic position.
struct GllData {
  bool valid = false;  // status A, and mode indicator not N
  std::optional<LatLon> position;
  std::optional<UtcTime> utc;
  char mode = 0;
};

// VTG, course over ground and ground speed.
struct VtgData {
  bool valid = true;  // mode indicator not N
  std::optional<double> cog_deg;
  std::optional<double> cog_magnetic_deg;
  std::optional<double> sog_kn;  // from the km/h field when the knots field is empty
  char mode = 0;
};

// HDT, true heading (a gyro compass).
struct HdtData {
  std::optional<double> heading_deg;
};

// HDG, heading from a magnetic sensor with its deviation and variation:
// magnetic = sensor + deviation, true = magnetic + variation (east positive).
struct HdgData {
  std::optional<double> sensor_heading_deg;
  std::optional<double> deviation_deg;
  std::optional<double> variation_deg;
  std::optional<double> magnetic_heading_deg;  // sensor + deviation (0 when not given)
  std::optional<double> heading_deg;           // true: empty without a variation
};

// THS, true heading and status.
struct ThsData {
  bool valid = false;  // mode A (autonomous), E (estimated), M (manual) or S (simulator)
  std::optional<double> heading_deg;
  char mode = 0;
};

// ROT, rate of turn; negative: bow turns to port.
struct RotData {
  bool valid = false;  // status A
  std::optional<double> rot_deg_per_min;
};

// OSD, own ship data (typically from a radar).
struct OsdData {
  bool heading_valid = false;  // heading status A
  std::optional<double> heading_deg;
  std::optional<double> course_deg;
  char course_reference = 0;  // B bottom, M manual, W water, R radar, P positioning system
  std::optional<double> speed_kn;
  char speed_reference = 0;
  std::optional<double> set_deg;   // current, manually entered
  std::optional<double> drift_kn;  // current speed, manually entered
  // Course and speed over ground: referenced to the bottom or a positioning system.
  bool over_ground() const {
    return (course_reference == 'B' || course_reference == 'P') &&
           (speed_reference == 'B' || speed_reference == 'P');
  }
};

// ZDA, time and date; empty before the receiver has a fix.
struct ZdaData {
  std::optional<UtcTime> utc;
  std::optional<UtcDate> date;
  std::optional<int> zone_hours;  // local zone: local time = UTC + zone
  std::optional<int> zone_minutes;
};

// TTM and TLL status: the life of a radar (or camera) target.
enum class TargetStatus { kQuery, kTracking, kLost };             // Q acquiring, T tracking, L lost
enum class TargetAcquisition { kAutomatic, kManual, kReported };  // A, M, R (e.g. from AIS)

// TTM, tracked target message (IEC 61162-1 TTM, 15 fields).
struct TtmData {
  int number = 0;  // 00..99
  double distance_nm = 0.0;
  double bearing_deg = 0.0;
  bool bearing_true = true;  // T, or R relative to own heading
  std::optional<double> speed_kn;
  std::optional<double> course_deg;
  bool course_true = true;
  std::optional<double> cpa_nm;
  std::optional<double> tcpa_min;  // negative: CPA passed
  std::string name;                // OpenCPN shows up to 20 characters
  TargetStatus status = TargetStatus::kTracking;
  bool reference_target = false;  // R: used to compute own speed over ground
  std::optional<UtcTime> utc;     // of the measurement
  TargetAcquisition acquisition = TargetAcquisition::kAutomatic;
};

// TLL, target latitude and longitude.
struct TllData {
  int number = 0;
  LatLon position;
  std::string name;
  std::optional<UtcTime> utc;
  TargetStatus status = TargetStatus::kTracking;
  bool reference_target = false;
};

// One decoded sentence; monostate when there is none.
using NmeaData = std::variant<std::monostate, RmcData, GgaData, GllData, VtgData, HdtData, HdgData,
                              ThsData, RotData, OsdData, ZdaData, TtmData, TllData>;

}  // namespace lookout
