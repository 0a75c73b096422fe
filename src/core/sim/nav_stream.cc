#include "core/sim/nav_stream.h"

#include "core/nav/ais_encode.h"
#include "core/nav/nmea_encode.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>

namespace lookout {
namespace {

constexpr double kGnssPeriodS = 1.0;
constexpr double kGyroPeriodS = 0.1;
constexpr int kStaticEvery = 6;          // AIS static data with every sixth position report
constexpr double kAisMinLatencyS = 0.2;  // fix to reception: the slot, and the receiver
constexpr double kAisLatencySpreadS = 0.8;
constexpr double kLatestS = 2.0;  // no sentence is received later than this after its time

// Hash keys of the draws: station (own ship's sensors, or a target's index + 100) and kind.
enum Draw : unsigned {
  kNorth = 1,
  kEast,
  kSog,
  kCog,
  kHeading,
  kPhase,
  kLatency,
};
constexpr unsigned kOwnStation = 1;

// The UTC of scenario time t: seconds of the day and the date, days carried over.
struct Utc {
  UtcTime time;
  UtcDate date;
};

// Days since 1970-01-01 of a civil date, and back (H. Hinnant's algorithms).
long DaysFromCivil(int y, int m, int d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}
UtcDate CivilFromDays(long z) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  UtcDate date;
  date.day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  date.month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  date.year = static_cast<int>(yoe + era * 400 + (date.month <= 2));
  return date;
}

Utc UtcAt(const Scenario& sc, double t) {
  const double seconds = sc.utc_seconds_of_day + t;
  const double days = std::floor(seconds / 86400.0);
  Utc utc;
  utc.time = UtcTimeFromSecondsOfDay(seconds - days * 86400.0);
  utc.date =
      CivilFromDays(DaysFromCivil(sc.utc_year, sc.utc_month, sc.utc_day) + static_cast<long>(days));
  return utc;
}

double Wrap360(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}

class NavStream {
 public:
  NavStream(const SceneModel& scene, double from_s, double to_s)
      : scene_(scene), sc_(scene.scenario()), from_s_(from_s), to_s_(to_s) {}

  std::vector<TimedSentence> Run() {
    Gnss();
    Gyro();
    for (size_t i = 0; i < sc_.targets.size(); ++i) {
      if (sc_.targets[i].ais) Ais(i);
    }
    std::stable_sort(out_.begin(), out_.end(), [](const TimedSentence& a, const TimedSentence& b) {
      return a.time_s < b.time_s;
    });
    return std::move(out_);
  }

 private:
  double Normal(unsigned station, unsigned draw, long index) const {
    return HashNormal(sc_.seed ^ 0x6e61760u, station, static_cast<unsigned>(index), draw);
  }
  double Uniform(unsigned station, unsigned draw, long index) const {
    return HashUniform(sc_.seed ^ 0x6e61760u, station, static_cast<unsigned>(index), draw);
  }
  void Emit(double time_s, std::string sentence) {
    if (time_s >= from_s_ && time_s < to_s_) out_.push_back({time_s, std::move(sentence)});
  }
  // Sample times k * period whose sentences may be received in the window.
  std::pair<long, long> Samples(double period_s, double phase_s = 0.0) const {
    const long first =
        std::max(0L, static_cast<long>(std::floor((from_s_ - kLatestS - phase_s) / period_s)));
    const long last = static_cast<long>(std::ceil((to_s_ - phase_s) / period_s));
    return {first, last};
  }

  void Gnss() {
    const NavSensorSpec& n = sc_.own_ship.nav;
    const auto [first, last] = Samples(kGnssPeriodS);
    for (long k = first; k <= last; ++k) {
      const double t = k * kGnssPeriodS;
      const OwnShipPose own = scene_.OwnShipAt(t);
      const Eigen::Vector2d error(n.position_sd_m * Normal(kOwnStation, kEast, k),
                                  n.position_sd_m * Normal(kOwnStation, kNorth, k));
      const LatLon position = scene_.ground().ToLatLon(own.east_north_m + error);
      const double sog_kn =
          std::max(0.0, own.speed_kn + n.sog_sd_kn * Normal(kOwnStation, kSog, k));
      const double cog_deg = Wrap360(own.cog_deg + n.cog_sd_deg * Normal(kOwnStation, kCog, k));
      const Utc utc = UtcAt(sc_, t);
      RmcData rmc;
      rmc.valid = true;
      rmc.utc = utc.time;
      rmc.position = position;
      rmc.sog_kn = sog_kn;
      rmc.cog_deg = cog_deg;
      rmc.date = utc.date;
      VtgData vtg;
      vtg.cog_deg = cog_deg;
      vtg.sog_kn = sog_kn;
      GgaData gga;
      gga.utc = utc.time;
      gga.position = position;
      gga.quality = 1;
      gga.satellites = 10;
      gga.hdop = 0.9;
      gga.altitude_m = sc_.rig.height_m + 3.0;
      const double received = t + n.gnss_latency_s;
      Emit(received, EncodeRmc(rmc));
      Emit(received + 0.005, EncodeVtg(vtg));
      Emit(received + 0.010, EncodeGga(gga));
    }
  }

  void Gyro() {
    const NavSensorSpec& n = sc_.own_ship.nav;
    const auto [first, last] = Samples(kGyroPeriodS);
    for (long k = first; k <= last; ++k) {
      const double t = k * kGyroPeriodS;
      const OwnShipPose own = scene_.OwnShipAt(t);
      HdtData hdt;
      hdt.heading_deg =
          Wrap360(own.heading_deg + n.heading_sd_deg * Normal(kOwnStation, kHeading, k));
      RotData rot;
      rot.valid = true;
      rot.rot_deg_per_min = own.rot_deg_per_min;
      const double received = t + n.gyro_latency_s;
      Emit(received, EncodeHdt(hdt));
      Emit(received + 0.001, EncodeRot(rot));
    }
  }

  // AIS ship types (ITU-R M.1371 Table 53) of the vessel models.
  static int ShipType(VesselType type) {
    switch (type) {
      case VesselType::kTanker:
        return 80;
      case VesselType::kFerry:
        return 60;
      case VesselType::kFishing:
        return 30;
      case VesselType::kSpeedboat:
        return 37;
      default:
        return 70;  // cargo
    }
  }

  void Ais(size_t index) {
    const TargetSpec& target = sc_.targets[index];
    const AisSpec& a = *target.ais;
    const VesselModel& model = scene_.vessels()[index];
    const unsigned station = 100u + static_cast<unsigned>(index);
    const double phase_s = a.interval_s * Uniform(station, kPhase, 0);
    const auto [first, last] = Samples(a.interval_s, phase_s);
    for (long k = first; k <= last; ++k) {
      const double t = phase_s + k * a.interval_s;
      const VesselTrack track = scene_.VesselTrackAt(index, t);
      const Eigen::Vector2d error(a.position_sd_m * Normal(station, kEast, k),
                                  a.position_sd_m * Normal(station, kNorth, k));
      AisMessage m;
      m.type = a.class_b ? 18 : 1;
      m.mmsi = a.mmsi;
      AisPositionReport& p = m.position.emplace();
      p.class_b = a.class_b;
      if (!a.class_b) {
        p.nav_status = 0;  // under way using engine
        p.rot_deg_per_min = track.turn_rate_deg_s * 60.0;
      }
      p.sog_kn = track.speed_kn;
      p.cog_deg = track.course_deg;
      p.heading_deg = std::fmod(std::round(track.course_deg), 360.0);
      p.position = scene_.ground().ToLatLon(track.east_north_m + error);
      p.utc_second = static_cast<int>(std::floor(UtcAt(sc_, t).time.second));
      const double received =
          t + kAisMinLatencyS + kAisLatencySpreadS * Uniform(station, kLatency, k);
      const char channel = k % 2 == 0 ? 'A' : 'B';
      for (const std::string& s : AisSentences(EncodeAisMessage(m), channel, 0)) Emit(received, s);
      if (k % kStaticEvery != 0) continue;

      AisStaticData s;
      s.name = a.name;
      if (!a.callsign.empty()) s.callsign = a.callsign;
      s.ship_type = ShipType(target.type);
      const int half_length = static_cast<int>(std::lround(0.5 * target.length_m));
      const int half_beam =
          static_cast<int>(std::lround(0.5 * (model.box_max.x() - model.box_min.x())));
      s.dimensions = AisDimensions{half_length, half_length, half_beam, half_beam};
      std::vector<AisMessage> statics;
      if (a.class_b) {
        for (int part : {0, 1}) {
          AisMessage b;
          b.type = 24;
          b.mmsi = a.mmsi;
          AisStaticData& d = b.static_data.emplace();
          d.part = part;
          if (part == 0) {
            d.name = s.name;
          } else {
            d.callsign = s.callsign;
            d.ship_type = s.ship_type;
            d.dimensions = s.dimensions;
          }
          statics.push_back(b);
        }
      } else {
        AisMessage five;
        five.type = 5;
        five.mmsi = a.mmsi;
        five.static_data = s;
        statics.push_back(five);
      }
      double at = received + 0.1;
      for (const AisMessage& message : statics) {
        const int sequence = static_cast<int>(k % 10);
        for (const std::string& line : AisSentences(EncodeAisMessage(message), channel, sequence)) {
          Emit(at, line);
        }
        at += 0.05;
      }
    }
  }

  const SceneModel& scene_;
  const Scenario& sc_;
  double from_s_, to_s_;
  std::vector<TimedSentence> out_;
};

}  // namespace

std::vector<TimedSentence> SimulateNavSentences(const SceneModel& scene, double from_s,
                                                double to_s) {
  return NavStream(scene, from_s, to_s).Run();
}

}  // namespace lookout
