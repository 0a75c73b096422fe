#include "core/sim/scenario.h"

#include "core/sim/hull_markers.h"
#include "core/util/check.h"
#include "core/util/random_draws.h"
#include "core/util/yaml_fields.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <random>

namespace lookout {
namespace {

struct TypeInfo {
  VesselType type;
  const char* name;
};
constexpr TypeInfo kTypes[] = {
    {VesselType::kCargo, "cargo"},         {VesselType::kTanker, "tanker"},
    {VesselType::kFerry, "ferry"},         {VesselType::kFishing, "fishing"},
    {VesselType::kSpeedboat, "speedboat"}, {VesselType::kBuoy, "buoy"},
    {VesselType::kPier, "pier"},
};

VesselType ParseType(const YamlFields& f) {
  const std::string name = f.String("type", "cargo");
  std::string known;
  for (const TypeInfo& t : kTypes) {
    if (name == t.name) return t.type;
    known += std::string(known.empty() ? "" : ", ") + t.name;
  }
  f.Fail("type", "unknown vessel type '" + name + "' (known: " + known + ")");
}

void ReadColor(const YamlFields& f, const char* key, double* rgb) {
  if (!f.Has(key)) return;
  const std::vector<double> c = f.Doubles(key, 3);
  for (int i = 0; i < 3; ++i) {
    if (c[i] < 0.0 || c[i] > 1.0) f.Fail(key, "colour components must be in [0, 1]");
    rgb[i] = c[i];
  }
}

SinusoidSpec ReadSinusoid(const YamlFields& f, SinusoidSpec s) {
  f.RejectUnknown({"amplitude_deg", "period_s", "phase_deg"});
  s.amplitude_deg = f.DoubleIn("amplitude_deg", s.amplitude_deg, 0.0, 45.0);
  s.period_s = f.DoubleIn("period_s", s.period_s, 0.5, 120.0);
  s.phase_deg = f.DoubleIn("phase_deg", s.phase_deg, -360.0, 360.0);
  return s;
}

void DefaultColors(TargetSpec* t, size_t index) {
  static const double kHulls[][3] = {{0.35, 0.08, 0.07},
                                     {0.08, 0.1, 0.12},
                                     {0.1, 0.16, 0.32},
                                     {0.85, 0.85, 0.82},
                                     {0.2, 0.3, 0.2}};
  const double* hull = kHulls[index % 5];
  if (t->type == VesselType::kFerry || t->type == VesselType::kSpeedboat) hull = kHulls[3];
  if (t->type == VesselType::kBuoy) {
    static const double kRed[3] = {0.8, 0.1, 0.08};
    hull = kRed;
  }
  if (t->type == VesselType::kPier) {
    static const double kConcrete[3] = {0.55, 0.53, 0.5};
    hull = kConcrete;
  }
  for (int i = 0; i < 3; ++i) t->hull_color[i] = hull[i];
}

// 6-bit ASCII (ITU-R M.1371 Annex 8 Table 47): upper case, digits and some punctuation.
bool IsSixBitText(const std::string& text) {
  for (char c : text) {
    if (c < 32 || c > 95) return false;
  }
  return true;
}

AisSpec ReadAis(const YamlFields& f, const TargetSpec& target) {
  f.RejectUnknown({"mmsi", "name", "callsign", "class", "interval_s", "position_sd_m"});
  if (target.fixed()) {
    f.Fail("", std::string("a ") + VesselTypeName(target.type) +
                   " sends AIS as an aid to navigation (message 21), which is not simulated");
  }
  AisSpec a;
  const double mmsi = f.Double("mmsi");
  if (mmsi < 1.0 || mmsi > 999999999.0 || mmsi != std::floor(mmsi)) {
    f.Fail("mmsi", "must be a whole number of up to 9 digits");
  }
  a.mmsi = static_cast<uint32_t>(mmsi);
  std::string name = target.name;
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  a.name = f.String("name", name.substr(0, 20));
  if (a.name.size() > 20 || !IsSixBitText(a.name)) {
    f.Fail("name", "must be at most 20 upper-case letters, digits, spaces or punctuation");
  }
  a.callsign = f.String("callsign", "");
  if (a.callsign.size() > 7 || !IsSixBitText(a.callsign)) {
    f.Fail("callsign", "must be at most 7 upper-case letters or digits");
  }
  const std::string cls = f.String("class", "A");
  if (cls != "A" && cls != "B") f.Fail("class", "must be A or B, got '" + cls + "'");
  a.class_b = cls == "B";
  a.interval_s = f.DoubleIn("interval_s", a.class_b ? 30.0 : 10.0, 1.0, 360.0);
  a.position_sd_m = f.DoubleIn("position_sd_m", a.position_sd_m, 0.0, 100.0);
  return a;
}

ManoeuvreSpec ReadManoeuvre(const YamlFields& f) {
  f.RejectUnknown({"start_s", "end_s", "turn_rate_deg_s", "speed_kn"});
  ManoeuvreSpec m;
  m.start_s = f.DoubleIn("start_s", 0.0, 0.0, 36000.0);
  m.end_s = f.DoubleIn("end_s", 0.0, 0.0, 36000.0);
  if (m.end_s <= m.start_s) f.Fail("end_s", "must be after start_s");
  if (f.Has("turn_rate_deg_s")) m.turn_rate_deg_s = f.DoubleIn("turn_rate_deg_s", 0.0, -10.0, 10.0);
  if (f.Has("speed_kn")) m.speed_kn = f.DoubleIn("speed_kn", 0.0, 0.0, 50.0);
  if (!m.turn_rate_deg_s && !m.speed_kn) {
    f.Fail("", "a manoeuvre needs turn_rate_deg_s (a turn) or speed_kn (a change of speed)");
  }
  return m;
}

// Turns must not overlap each other, nor speed changes each other.
void CheckManoeuvres(const YamlFields& own, const std::vector<ManoeuvreSpec>& manoeuvres) {
  for (size_t i = 0; i < manoeuvres.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const ManoeuvreSpec& a = manoeuvres[i];
      const ManoeuvreSpec& b = manoeuvres[j];
      const bool overlap = a.start_s < b.end_s && b.start_s < a.end_s;
      if (!overlap) continue;
      if (a.turn_rate_deg_s && b.turn_rate_deg_s) {
        own.Fail("manoeuvres[" + std::to_string(i) + "]",
                 "turns overlap manoeuvres[" + std::to_string(j) + "]");
      }
      if (a.speed_kn && b.speed_kn) {
        own.Fail("manoeuvres[" + std::to_string(i) + "]",
                 "speed changes overlap manoeuvres[" + std::to_string(j) + "]");
      }
    }
  }
}

NavSensorSpec ReadNavSensors(const YamlFields& f) {
  f.RejectUnknown({"position_sd_m", "sog_sd_kn", "cog_sd_deg", "heading_sd_deg", "gnss_latency_s",
                   "gyro_latency_s"});
  NavSensorSpec n;
  n.position_sd_m = f.DoubleIn("position_sd_m", n.position_sd_m, 0.0, 100.0);
  n.sog_sd_kn = f.DoubleIn("sog_sd_kn", n.sog_sd_kn, 0.0, 5.0);
  n.cog_sd_deg = f.DoubleIn("cog_sd_deg", n.cog_sd_deg, 0.0, 20.0);
  n.heading_sd_deg = f.DoubleIn("heading_sd_deg", n.heading_sd_deg, 0.0, 10.0);
  n.gnss_latency_s = f.DoubleIn("gnss_latency_s", n.gnss_latency_s, 0.0, 2.0);
  n.gyro_latency_s = f.DoubleIn("gyro_latency_s", n.gyro_latency_s, 0.0, 2.0);
  return n;
}

// "2024-06-21T12:00:00Z" (the Z optional, seconds may have a fraction).
void ReadUtcStart(const YamlFields& top, Scenario* s) {
  if (!top.Has("utc_start")) return;
  const std::string text = top.String("utc_start");
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;
  double second = 0.0;
  char z = 0;
  const int n = std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%c", &year, &month, &day, &hour,
                            &minute, &second, &z);
  if (n < 6 || (n == 7 && z != 'Z') || year < 2000 || year > 2099 || month < 1 || month > 12 ||
      day < 1 || day > 31 || hour > 23 || minute > 59 || second < 0.0 || second >= 60.0) {
    top.Fail("utc_start", "must be a UTC time like 2024-06-21T12:00:00Z, got '" + text + "'");
  }
  s->utc_year = year;
  s->utc_month = month;
  s->utc_day = day;
  s->utc_seconds_of_day = hour * 3600.0 + minute * 60.0 + second;
}

TargetSpec ReadTarget(const YamlFields& f, size_t index) {
  f.RejectUnknown({"name", "type", "length_m", "beam_m", "height_m", "start", "course_deg",
                   "speed_kn", "turn_rate_deg_s", "hull_color", "superstructure_color", "ais"});
  TargetSpec t;
  t.name = f.String("name", "target" + std::to_string(index + 1));
  t.type = ParseType(f);
  const bool small = t.type == VesselType::kBuoy || t.type == VesselType::kSpeedboat;
  t.length_m = f.DoubleIn("length_m", small ? 3.0 : 100.0, 1.0, 400.0);
  t.beam_m = f.DoubleIn("beam_m", 0.0, 0.0, 80.0);
  t.height_m = f.DoubleIn("height_m", 0.0, 0.0, 80.0);
  const YamlFields start = f.Map("start");
  start.RejectUnknown({"x_m", "z_m"});
  t.start_x_m = start.Double("x_m");
  t.start_z_m = start.Double("z_m");
  if (std::hypot(t.start_x_m, t.start_z_m) > 60000.0) start.Fail("", "must lie within 60 km");
  t.course_deg = f.DoubleIn("course_deg", 0.0, -360.0, 360.0);
  t.speed_kn = f.DoubleIn("speed_kn", 0.0, 0.0, 60.0);
  t.turn_rate_deg_s = f.DoubleIn("turn_rate_deg_s", 0.0, -10.0, 10.0);
  if (t.fixed() && (t.speed_kn != 0.0 || t.turn_rate_deg_s != 0.0)) {
    f.Fail("speed_kn", std::string("a ") + VesselTypeName(t.type) + " is fixed: leave speed 0");
  }
  DefaultColors(&t, index);
  ReadColor(f, "hull_color", t.hull_color);
  ReadColor(f, "superstructure_color", t.super_color);
  if (f.Has("ais")) t.ais = ReadAis(f.Map("ais"), t);
  return t;
}

HullMarkerSpec ReadHullMarker(const YamlFields& f, size_t index,
                              const std::vector<HullMarkerSpec>& before) {
  f.RejectUnknown({"name", "position_ship_m", "size_m", "turn_deg"});
  HullMarkerSpec m;
  m.name = f.String("name", "marker" + std::to_string(index + 1));
  if (m.name.empty()) f.Fail("name", "must not be empty");
  for (const HullMarkerSpec& other : before) {
    if (other.name == m.name) f.Fail("name", "'" + m.name + "' is used by another marker");
  }
  const std::vector<double> p = f.Doubles("position_ship_m", 3);
  m.position_ship_m = Eigen::Vector3d(p[0], p[1], p[2]);
  if (!m.position_ship_m.allFinite() || m.position_ship_m.norm() > 500.0) {
    f.Fail("position_ship_m", "must be finite and within 500 m of the ship frame's origin");
  }
  m.size_m = f.DoubleIn("size_m", m.size_m, 0.05, 20.0);
  m.turn_deg = f.DoubleIn("turn_deg", m.turn_deg, -45.0, 45.0);
  return m;
}

}  // namespace

const char* VesselTypeName(VesselType type) {
  for (const TypeInfo& t : kTypes) {
    if (t.type == type) return t.name;
  }
  return "cargo";
}

int Scenario::FrameCount() const {
  return std::max(1, static_cast<int>(std::lround(duration_s * fps)));
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& file_label) {
  const YAML::Node root = ParseYamlText(yaml_text, file_label);
  if (!root.IsMap()) throw Error(file_label + ": a scenario must be a map of key: value");
  const YamlFields top(root, file_label, "");
  top.RejectUnknown({"duration_s", "fps", "seed", "supersampling", "utc_start", "rig", "own_ship",
                     "environment", "targets"});
  Scenario s;
  s.source_file = file_label;
  s.yaml_text = yaml_text;
  s.duration_s = top.DoubleIn("duration_s", s.duration_s, 0.1, 3600.0);
  s.fps = top.DoubleIn("fps", s.fps, 0.5, 120.0);
  s.seed = static_cast<unsigned>(top.Int("seed", 1, 0, 1 << 30));
  s.supersampling = top.Int("supersampling", s.supersampling, 4, 16);
  ReadUtcStart(top, &s);

  const YamlFields rig = top.MapOrEmpty("rig");
  rig.RejectUnknown({"baseline_m", "height_m", "tilt_deg", "camera", "misalignment_deg",
                     "vibration_deg", "timestamp_jitter_ms", "gain_spread", "hull_markers"});
  SimRigSpec& r = s.rig;
  r.baseline_m = rig.DoubleIn("baseline_m", r.baseline_m, 0.1, 200.0);
  r.height_m = rig.DoubleIn("height_m", r.height_m, 0.5, 200.0);
  r.tilt_deg = rig.DoubleIn("tilt_deg", r.tilt_deg, -30.0, 30.0);
  r.misalignment_deg = rig.DoubleIn("misalignment_deg", r.misalignment_deg, 0.0, 5.0);
  r.vibration_deg = rig.DoubleIn("vibration_deg", r.vibration_deg, 0.0, 2.0);
  r.timestamp_jitter_ms = rig.DoubleIn("timestamp_jitter_ms", r.timestamp_jitter_ms, 0.0, 500.0);
  r.gain_spread = rig.DoubleIn("gain_spread", r.gain_spread, 0.0, 0.3);
  const YamlFields cam = rig.MapOrEmpty("camera");
  cam.RejectUnknown({"width_px", "height_px", "hfov_deg", "blur_px", "distortion_model", "k1", "k2",
                     "p1", "p2", "k3"});
  r.camera.width_px = cam.Int("width_px", r.camera.width_px, 16, 8192);
  r.camera.height_px = cam.Int("height_px", r.camera.height_px, 16, 8192);
  r.camera.hfov_deg = cam.DoubleIn("hfov_deg", r.camera.hfov_deg, 1.0, 120.0);
  r.camera.blur_px = cam.DoubleIn("blur_px", r.camera.blur_px, 0.0, 5.0);
  Distortion& d = r.camera.distortion;
  d.k1 = cam.DoubleIn("k1", 0.0, -1.0, 1.0);
  d.k2 = cam.DoubleIn("k2", 0.0, -1.0, 1.0);
  d.p1 = cam.DoubleIn("p1", 0.0, -0.1, 0.1);
  d.p2 = cam.DoubleIn("p2", 0.0, -0.1, 0.1);
  d.k3 = cam.DoubleIn("k3", 0.0, -1.0, 1.0);
  // The dissertation's model (Eq. 2-31 to 2-36) has no tangential or k3 terms.
  const std::string model = cam.String("distortion_model", "opencv");
  if (model == "radial_corrective") {
    if (d.p1 != 0.0 || d.p2 != 0.0 || d.k3 != 0.0) {
      cam.Fail("distortion_model", "radial_corrective takes k1 and k2 only: leave p1, p2, k3 out");
    }
    d.model = DistortionModel::kRadialCorrective;
  } else if (model != "opencv") {
    cam.Fail("distortion_model", "must be opencv or radial_corrective, got '" + model + "'");
  } else {
    d.model = DistortionModel::kOpenCV;
  }
  if (d.IsNone()) d.model = DistortionModel::kNone;
  const std::vector<YamlFields> markers = rig.List("hull_markers");
  for (size_t i = 0; i < markers.size(); ++i) {
    r.hull_markers.push_back(ReadHullMarker(markers[i], i, r.hull_markers));
  }

  const YamlFields own = top.MapOrEmpty("own_ship");
  own.RejectUnknown({"speed_kn", "lat_deg", "lon_deg", "heading_deg", "roll", "pitch", "yaw",
                     "manoeuvres", "nav"});
  OwnShipSpec& o = s.own_ship;
  o.speed_kn = own.DoubleIn("speed_kn", o.speed_kn, 0.0, 50.0);
  o.lat_deg = own.DoubleIn("lat_deg", o.lat_deg, -85.0, 85.0);
  o.lon_deg = own.DoubleIn("lon_deg", o.lon_deg, -180.0, 180.0);
  o.heading_deg = own.DoubleIn("heading_deg", o.heading_deg, 0.0, 360.0);
  o.roll = ReadSinusoid(own.MapOrEmpty("roll"), o.roll);
  o.pitch = ReadSinusoid(own.MapOrEmpty("pitch"), o.pitch);
  o.yaw = ReadSinusoid(own.MapOrEmpty("yaw"), o.yaw);
  for (const YamlFields& m : own.List("manoeuvres")) o.manoeuvres.push_back(ReadManoeuvre(m));
  CheckManoeuvres(own, o.manoeuvres);
  o.nav = ReadNavSensors(own.MapOrEmpty("nav"));

  const YamlFields env = top.MapOrEmpty("environment");
  env.RejectUnknown({"sun", "sea_state", "glitter", "haze_visibility_km", "clouds", "noise_sigma",
                     "sea_reflection"});
  EnvironmentSpec& e = s.environment;
  const YamlFields sun = env.MapOrEmpty("sun");
  sun.RejectUnknown({"elevation_deg", "azimuth_deg"});
  e.sun_elevation_deg = sun.DoubleIn("elevation_deg", e.sun_elevation_deg, -10.0, 90.0);
  e.sun_azimuth_deg = sun.DoubleIn("azimuth_deg", e.sun_azimuth_deg, -360.0, 360.0);
  e.sea_state = env.Int("sea_state", e.sea_state, 0, 9);
  e.glitter = env.DoubleIn("glitter", e.glitter, 0.0, 1.0);
  e.haze_visibility_km = env.DoubleIn("haze_visibility_km", e.haze_visibility_km, 0.2, 1000.0);
  e.clouds = env.DoubleIn("clouds", e.clouds, 0.0, 1.0);
  e.noise_sigma = env.DoubleIn("noise_sigma", e.noise_sigma, 0.0, 50.0);
  e.sea_reflection = env.DoubleIn("sea_reflection", e.sea_reflection, 0.0, 1.0);

  const std::vector<YamlFields> targets = top.List("targets");
  for (size_t i = 0; i < targets.size(); ++i) s.targets.push_back(ReadTarget(targets[i], i));
  return s;
}

Scenario LoadScenario(const std::string& path) {
  return ParseScenario(ReadTextFile(path, "scenario file"), path);
}

StereoRig ScenarioRig(const Scenario& s) {
  const SimRigSpec& r = s.rig;
  StereoRig rig = MakeStandardRig(
      r.baseline_m, r.height_m,
      Intrinsics::FromHfov(r.camera.width_px, r.camera.height_px, r.camera.hfov_deg));
  rig.name = "simulated " + std::to_string(r.baseline_m) + " m rig";
  std::mt19937 rng(s.seed * 7919u + 17u);
  std::normal_distribution<double> misalign(0.0, r.misalignment_deg);
  for (Side side : {Side::kLeft, Side::kRight}) {
    RigCamera& cam = rig.camera(side);
    cam.distortion = r.camera.distortion;
    // A camera pitched down by tilt_deg has φx = -tilt_deg (Eq. 7-2 in the Y-down frame).
    cam.phi_deg = Eigen::Vector3d(-r.tilt_deg, 0.0, 0.0);
    if (r.misalignment_deg > 0.0) {
      cam.phi_deg += DrawVector3(misalign, rng);
    }
  }
  rig.hull_points = HullPointsOfMarkers(rig, r.hull_markers);
  return rig;
}

}  // namespace lookout
