// Sentence decoders, one small function per sentence, chosen from a table by formatter. Field
// numbers and meanings follow IEC 61162-1 (NMEA 0183 4.x); fields are counted from 1.
#include "core/nav/nmea_decode.h"

#include "core/nav/nmea_fields.h"
#include "core/util/units.h"

#include <iterator>

namespace lookout {
namespace {

constexpr double kMaxSpeedKn = 1000.0;  // beyond any ship: a corrupt field
constexpr double kKmPerNm = kNauticalMileM / 1000.0;
constexpr double kStatuteMileNm = 1609.344 / kNauticalMileM;
// FAA mode indicator (NMEA 2.3 and later); N: data not valid.
constexpr std::string_view kModes = "ADEFMNPRS";

// Distance or speed in nautical miles (knots) from TTM's and OSD's unit letter K, N or S.
std::optional<double> ToNauticalMiles(std::optional<double> value, char unit) {
  if (!value) return value;
  if (unit == 'K') return *value / kKmPerNm;
  if (unit == 'S') return *value * kStatuteMileNm;
  return value;
}

// RMC: 1 UTC, 2 status A/V, 3-6 position, 7 SOG kn, 8 COG true, 9 date ddmmyy,
// 10-11 magnetic variation E/W, 12 mode indicator, 13 navigational status.
NmeaData DecodeRmc(NmeaFields& f) {
  RmcData d;
  d.utc = f.Time(1);
  const char status = f.Letter(2, "status", "AV");
  d.position = f.Position(3);
  d.sog_kn = f.Number(7, "speed over ground", 0.0, kMaxSpeedKn);
  d.cog_deg = f.Angle(8, "course over ground");
  d.date = f.Date(9);
  d.magnetic_variation_deg = f.EastWest(10, 11, "magnetic variation", 180.0);
  d.mode = f.Letter(12, "mode indicator", kModes);
  d.valid = status == 'A' && d.mode != 'N';
  return d;
}

// GGA: 1 UTC, 2-5 position, 6 quality, 7 satellites, 8 HDOP, 9-10 altitude M,
// 11-12 geoid separation M, 13 age of differential data, 14 station id.
NmeaData DecodeGga(NmeaFields& f) {
  GgaData d;
  d.utc = f.Time(1);
  d.position = f.Position(2);
  d.quality = f.Integer(6, "quality indicator", 0, 8).value_or(0);
  d.satellites = f.Integer(7, "satellites in use", 0, 99);
  d.hdop = f.Number(8, "HDOP", 0.0, 100.0);
  d.altitude_m = f.Number(9, "altitude", -10000.0, 100000.0);
  f.Unit(10, "altitude unit", 'M');
  d.valid = d.quality > 0;
  return d;
}

// GLL: 1-4 position, 5 UTC, 6 status A/V, 7 mode indicator.
NmeaData DecodeGll(NmeaFields& f) {
  GllData d;
  d.position = f.Position(1);
  d.utc = f.Time(5);
  const char status = f.Letter(6, "status", "AV");
  d.mode = f.Letter(7, "mode indicator", kModes);
  d.valid = status == 'A' && d.mode != 'N';
  return d;
}

// VTG: 1-2 COG true T, 3-4 COG magnetic M, 5-6 SOG N (knots), 7-8 SOG K (km/h), 9 mode.
NmeaData DecodeVtg(NmeaFields& f) {
  VtgData d;
  d.cog_deg = f.Angle(1, "course over ground");
  f.Unit(2, "course reference", 'T');
  d.cog_magnetic_deg = f.Angle(3, "magnetic course over ground");
  f.Unit(4, "magnetic course reference", 'M');
  d.sog_kn = f.Number(5, "speed over ground", 0.0, kMaxSpeedKn);
  f.Unit(6, "speed unit", 'N');
  const std::optional<double> sog_kmh =
      f.Number(7, "speed over ground", 0.0, kMaxSpeedKn * kKmPerNm);
  f.Unit(8, "speed unit", 'K');
  if (!d.sog_kn && sog_kmh) d.sog_kn = *sog_kmh / kKmPerNm;
  d.mode = f.Letter(9, "mode indicator", kModes);
  d.valid = d.mode != 'N';
  return d;
}

// HDT: 1 heading, 2 T.
NmeaData DecodeHdt(NmeaFields& f) {
  HdtData d;
  d.heading_deg = f.Angle(1, "heading");
  f.Unit(2, "heading reference", 'T');
  return d;
}

// HDG: 1 magnetic sensor heading, 2-3 deviation E/W, 4-5 variation E/W.
NmeaData DecodeHdg(NmeaFields& f) {
  HdgData d;
  d.sensor_heading_deg = f.Angle(1, "magnetic sensor heading");
  d.deviation_deg = f.EastWest(2, 3, "magnetic deviation", 180.0);
  d.variation_deg = f.EastWest(4, 5, "magnetic variation", 180.0);
  if (d.sensor_heading_deg) {
    // No deviation given: the sensor is taken as compensated.
    d.magnetic_heading_deg = WrapDeg360(*d.sensor_heading_deg + d.deviation_deg.value_or(0.0));
    if (d.variation_deg) d.heading_deg = WrapDeg360(*d.magnetic_heading_deg + *d.variation_deg);
  }
  return d;
}

// THS: 1 true heading, 2 mode A autonomous, E estimated, M manual, S simulator, V not valid.
NmeaData DecodeThs(NmeaFields& f) {
  ThsData d;
  d.heading_deg = f.Angle(1, "heading");
  d.mode = f.Letter(2, "mode indicator", "AEMSV");
  d.valid = d.mode != 0 && d.mode != 'V';
  return d;
}

// ROT: 1 rate of turn in degrees per minute ("-": bow turns to port), 2 status A/V.
NmeaData DecodeRot(NmeaFields& f) {
  RotData d;
  d.rot_deg_per_min = f.Number(1, "rate of turn", -3600.0, 3600.0);
  d.valid = f.Letter(2, "status", "AV") == 'A';
  return d;
}

// OSD: 1 heading true, 2 heading status A/V, 3 course true, 4 course reference, 5 speed,
// 6 speed reference, 7 set true, 8 drift, 9 speed units K/N/S.
NmeaData DecodeOsd(NmeaFields& f) {
  OsdData d;
  d.heading_deg = f.Angle(1, "heading");
  d.heading_valid = f.Letter(2, "heading status", "AV") == 'A';
  d.course_deg = f.Angle(3, "course");
  d.course_reference = f.Letter(4, "course reference", "BMWRP");
  const std::optional<double> speed = f.Number(5, "speed", 0.0, kMaxSpeedKn);
  d.speed_reference = f.Letter(6, "speed reference", "BMWRP");
  d.set_deg = f.Angle(7, "set");
  const std::optional<double> drift = f.Number(8, "drift", 0.0, kMaxSpeedKn);
  const char unit = f.Letter(9, "speed units", "KNS");
  d.speed_kn = ToNauticalMiles(speed, unit);
  d.drift_kn = ToNauticalMiles(drift, unit);
  return d;
}

// ZDA: 1 UTC, 2 day, 3 month, 4 year, 5 local zone hours, 6 local zone minutes.
NmeaData DecodeZda(NmeaFields& f) {
  ZdaData d;
  d.utc = f.Time(1);
  const std::optional<int> day = f.Integer(2, "day", 1, 31);
  const std::optional<int> month = f.Integer(3, "month", 1, 12);
  const std::optional<int> year = f.Integer(4, "year", 1980, 9999);
  if (day && month && year) d.date = UtcDate{*year, *month, *day};
  d.zone_hours = f.Integer(5, "local zone hours", -13, 13);
  d.zone_minutes = f.Integer(6, "local zone minutes", 0, 59);
  return d;
}

TargetStatus ToTargetStatus(char letter) {
  if (letter == 'Q') return TargetStatus::kQuery;
  if (letter == 'L') return TargetStatus::kLost;
  return TargetStatus::kTracking;
}

// TTM: 1 target number, 2 distance, 3 bearing, 4 T/R, 5 speed, 6 course, 7 T/R, 8 CPA,
// 9 TCPA (minutes, "-" past), 10 units K/N/S, 11 name, 12 status L/Q/T, 13 reference target R,
// 14 UTC, 15 acquisition A/M/R. Fields 14-15 are missing in older talkers. An empty bearing or
// course reference counts as true, as OpenCPN reads radar_pi's TTM.
NmeaData DecodeTtm(NmeaFields& f) {
  TtmData d;
  d.number = f.Integer(1, "target number", 0, 99).value_or(0);
  const std::optional<double> distance = f.Number(2, "distance", 0.0, 10000.0);
  d.bearing_deg = f.Angle(3, "bearing").value_or(0.0);
  d.bearing_true = f.Letter(4, "bearing reference", "TR") != 'R';
  const std::optional<double> speed = f.Number(5, "speed", 0.0, kMaxSpeedKn);
  d.course_deg = f.Angle(6, "course");
  d.course_true = f.Letter(7, "course reference", "TR") != 'R';
  const std::optional<double> cpa = f.Number(8, "CPA", 0.0, 10000.0);
  d.tcpa_min = f.Number(9, "TCPA", -100000.0, 100000.0);
  const char unit = f.Letter(10, "units", "KNS");
  d.distance_nm = ToNauticalMiles(distance, unit).value_or(0.0);
  d.speed_kn = ToNauticalMiles(speed, unit);
  d.cpa_nm = ToNauticalMiles(cpa, unit);
  d.name = f.Text(11);
  d.status = ToTargetStatus(f.Letter(12, "target status", "LQT"));
  d.reference_target = f.Letter(13, "reference target", "R") == 'R';
  d.utc = f.Time(14);
  const char acquisition = f.Letter(15, "acquisition type", "AMR");
  d.acquisition = acquisition == 'M'   ? TargetAcquisition::kManual
                  : acquisition == 'R' ? TargetAcquisition::kReported
                                       : TargetAcquisition::kAutomatic;
  return d;
}

// TLL: 1 target number, 2-5 position, 6 name, 7 UTC, 8 status L/Q/T, 9 reference target R.
NmeaData DecodeTll(NmeaFields& f) {
  TllData d;
  d.number = f.Integer(1, "target number", 0, 99).value_or(0);
  const std::optional<LatLon> position = f.Position(2);
  if (!position) f.Missing(2, "target latitude");
  d.position = position.value_or(LatLon{});
  d.name = f.Text(6);
  d.utc = f.Time(7);
  d.status = ToTargetStatus(f.Letter(8, "target status", "LQT"));
  d.reference_target = f.Letter(9, "reference target", "R") == 'R';
  return d;
}

struct SentenceDecoder {
  std::string_view formatter;
  int min_fields;
  int max_fields;
  NmeaData (*decode)(NmeaFields&);
};

// Field counts as the sentences grew over NMEA 0183 versions: RMC's mode indicator came in
// 2.3, its navigational status in 4.1; TTM's time and acquisition type in 3.0.
constexpr SentenceDecoder kDecoders[] = {
    {"RMC", 11, 13, DecodeRmc}, {"GGA", 14, 14, DecodeGga}, {"GLL", 6, 7, DecodeGll},
    {"VTG", 8, 9, DecodeVtg},   {"HDT", 2, 2, DecodeHdt},   {"HDG", 5, 5, DecodeHdg},
    {"THS", 2, 2, DecodeThs},   {"ROT", 2, 2, DecodeRot},   {"OSD", 9, 9, DecodeOsd},
    {"ZDA", 6, 6, DecodeZda},   {"TTM", 13, 15, DecodeTtm}, {"TLL", 9, 9, DecodeTll},
};

}  // namespace

NmeaDecoded DecodeNmeaSentence(const NmeaSentence& sentence) {
  NmeaDecoded result;
  result.source = sentence.address();
  result.long_line = sentence.long_line;
  // Only parametric sentences ('$'), not proprietary ones that happen to share a formatter.
  const SentenceDecoder* decoder = nullptr;
  if (sentence.start == '$' && sentence.talker != "P") {
    for (const SentenceDecoder& d : kDecoders) {
      if (d.formatter == sentence.formatter) decoder = &d;
    }
  }
  if (decoder == nullptr) {
    result.error = NmeaError::kUnknownSentence;
    result.message = result.source + ": not a sentence Lookout decodes";
    return result;
  }
  const int count = static_cast<int>(sentence.fields.size());
  if (count < decoder->min_fields || count > decoder->max_fields) {
    result.error = NmeaError::kWrongFieldCount;
    result.message =
        result.source + " has " + std::to_string(count) + " fields, expected " +
        std::to_string(decoder->min_fields) +
        (decoder->max_fields == decoder->min_fields ? ""
                                                    : " to " + std::to_string(decoder->max_fields));
    return result;
  }
  NmeaFields fields(sentence);
  NmeaData data = decoder->decode(fields);
  if (fields.failed()) {
    result.error = fields.error();
    result.message = fields.message();
    return result;
  }
  result.data = std::move(data);
  return result;
}

NmeaDecoded DecodeNmeaLine(std::string_view line) {
  NmeaParseResult parsed = ParseNmeaSentence(line);
  if (!parsed.ok()) {
    NmeaDecoded result;
    result.error = parsed.error;
    result.message = std::move(parsed.message);
    return result;
  }
  return DecodeNmeaSentence(parsed.sentence);
}

std::vector<std::string> DecodedNmeaFormatters() {
  std::vector<std::string> names;
  for (const SentenceDecoder& d : kDecoders) names.emplace_back(d.formatter);
  return names;
}

}  // namespace lookout
