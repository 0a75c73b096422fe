#pragma once

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lookout {

// A simulated encounter, as read from a scenario YAML file (resources/scenarios/*.yaml).
// World frame of ch. 7: Z ahead along own heading, X to starboard, Y up; courses and bearings
// clockwise from own heading (at t = 0 for the targets' start and course: the targets move on
// the Earth, and when own ship turns, the scene turns about it). Every field has a default;
// unknown keys are rejected.

struct SimCameraSpec {
  int width_px = 720;
  int height_px = 480;
  double hfov_deg = 43.0;
  double blur_px = 0.7;  // lens and sensor spread: s.d. of a Gaussian, pixels (0: none)
  // The lens, both cameras: k1, k2, p1, p2, k3 with distortion_model opencv (the default) or
  // radial_corrective (the dissertation's, k1 and k2 only); none when all are 0.
  Distortion distortion;
};

// A flat square board fixed to the own ship's hull (forecastle, foremast), facing aft toward the
// cameras, with a 2x2 black and white checker whose centre is the reference point: a hull
// point of ch. 7.2.2 for re-estimating each camera's rotation to the ship every frame.
struct HullMarkerSpec {
  std::string name;
  Eigen::Vector3d position_ship_m = Eigen::Vector3d::Zero();  // checker centre, ship frame
  double size_m = 1.5;                                        // side of the board
  // The checker is turned on the board by this much (counter-clockwise as seen from aft), so
  // that its edges cross the pixel grid at every phase and the sub-pixel error of locating
  // it averages out along them (the slanted-edge principle); 0 keeps it square to the board.
  double turn_deg = 15.0;
};

struct SimRigSpec {
  double baseline_m = 8.14;  // the dissertation's rig
  double height_m = 20.0;    // cameras above the sea
  double tilt_deg = 0.0;     // both cameras pitched down by this much (bow-up positive: -)
  SimCameraSpec camera;
  double misalignment_deg = 0.0;     // s.d. of each camera's fixed φx, φy, φz (drawn from seed)
  double vibration_deg = 0.0;        // s.d. of each camera's per-frame rotation jitter
  double timestamp_jitter_ms = 0.0;  // s.d. of each camera's capture time jitter
  double gain_spread = 0.03;         // s.d. of each camera's per-channel gain (colour mismatch)
  std::vector<HullMarkerSpec> hull_markers;  // none by default
};

struct SinusoidSpec {
  double amplitude_deg = 0.0;
  double period_s = 8.0;
  double phase_deg = 0.0;
};

// A change of own ship's course or speed between two times. With turn_rate_deg_s the ship
// turns at that rate of turn (positive to starboard) from start_s to end_s; with speed_kn its
// speed over ground changes linearly from what it was at start_s to speed_kn at end_s.
struct ManoeuvreSpec {
  double start_s = 0.0;
  double end_s = 0.0;
  std::optional<double> turn_rate_deg_s;
  std::optional<double> speed_kn;
};

// Own ship's navigation sensors as the simulator writes them to nav.nmea: a GNSS receiver
// (RMC, VTG, GGA at 1 Hz) and a gyro compass (HDT and ROT at 10 Hz). Errors are white, drawn
// per sentence from the seed.
struct NavSensorSpec {
  double position_sd_m = 1.5;    // GNSS position, each of north and east
  double sog_sd_kn = 0.05;       // GNSS speed over ground
  double cog_sd_deg = 0.2;       // GNSS course over ground
  double heading_sd_deg = 0.05;  // gyro heading
  double gnss_latency_s = 0.05;  // GNSS fix to its sentences on the network
  double gyro_latency_s = 0.01;  // heading sample to HDT
};

struct OwnShipSpec {
  double speed_kn = 12.0;  // over ground at the start
  // Start position and true heading. The simulator's ground is the plane tangent to the
  // ellipsoid at the start position (nav/geodesy.h): over a few kilometres its north is the
  // start meridian's.
  double lat_deg = 50.0;
  double lon_deg = -2.0;
  double heading_deg = 0.0;
  SinusoidSpec roll{0.0, 8.0, 0.0};
  SinusoidSpec pitch{0.0, 12.0, 0.0};
  // Yaw in a seaway: the heading swings about the course over ground (which follows the
  // manoeuvres only); the world frame turns with the heading.
  SinusoidSpec yaw{0.0, 10.0, 0.0};
  std::vector<ManoeuvreSpec> manoeuvres;  // turns do not overlap, nor do speed changes
  NavSensorSpec nav;
};

// A target's AIS station: position reports (message 1 for class A, 18 for class B) every
// interval_s, static data (5; 24 parts A and B) with every sixth report, from the first.
struct AisSpec {
  uint32_t mmsi = 0;
  std::string name;      // 6-bit ASCII, up to 20 characters; default: the target's, upper case
  std::string callsign;  // up to 7 characters; empty: not available
  bool class_b = false;
  double interval_s = 10.0;    // class A 10 s (2-10 s under way), class B 30 s by default
  double position_sd_m = 3.0;  // the station's GNSS error, each of north and east
};

struct EnvironmentSpec {
  double sun_elevation_deg = 30.0;
  double sun_azimuth_deg = 20.0;     // relative to own heading, clockwise
  int sea_state = 3;                 // Douglas sea state 0-9: wave slope spread and swell
  double glitter = 0.5;              // 0 none .. 1 strong sun glitter
  double haze_visibility_km = 15.0;  // meteorological visibility (Koschmieder)
  double clouds = 0.3;               // cloud cover 0..1
  double noise_sigma = 1.5;          // sensor noise, grey levels (s.d.)
  double sea_reflection = 1.0;       // share of the Fresnel sky reflection (0: a matte sea)
};

enum class VesselType { kCargo, kTanker, kFerry, kFishing, kSpeedboat, kBuoy, kPier };
const char* VesselTypeName(VesselType type);

struct TargetSpec {
  std::string name;
  VesselType type = VesselType::kCargo;
  double length_m = 100.0;
  double beam_m = 0.0;     // 0: from the type's proportions
  double height_m = 0.0;   // 0: from the type's proportions (top of the superstructure)
  double start_x_m = 0.0;  // position at t = 0, world frame (relative to own heading then)
  double start_z_m = 1000.0;
  double course_deg = 0.0;       // over ground, relative to own heading at t = 0, clockwise
  double speed_kn = 0.0;         // over ground; buoys and piers are fixed (speed 0)
  double turn_rate_deg_s = 0.0;  // positive turns to starboard
  double hull_color[3] = {0.25, 0.22, 0.2};  // RGB 0..1; defaults depend on the type
  double super_color[3] = {0.9, 0.9, 0.88};
  std::optional<AisSpec> ais;  // none: a vessel without AIS (the small craft)
  bool fixed() const { return type == VesselType::kBuoy || type == VesselType::kPier; }
};

struct Scenario {
  std::string source_file;  // the YAML it came from, for messages
  std::string yaml_text;    // the file's text, copied into recordings
  double duration_s = 20.0;
  double fps = 10.0;
  unsigned seed = 1;
  int supersampling = 4;  // samples per pixel side on edges (4 -> 16 samples)
  // UTC at time 0, for the navigation sentences: date and seconds of the day.
  int utc_year = 2024, utc_month = 6, utc_day = 21;
  double utc_seconds_of_day = 12 * 3600.0;
  SimRigSpec rig;
  OwnShipSpec own_ship;
  EnvironmentSpec environment;
  std::vector<TargetSpec> targets;

  int FrameCount() const;
};

// Throws lookout::Error naming the file and the key ("demo.yaml: targets[1].speed_kn: ...").
Scenario LoadScenario(const std::string& path);
Scenario ParseScenario(const std::string& yaml_text, const std::string& file_label);

// The rig the scenario describes, with each camera's fixed misalignment drawn from the seed,
// and its hull markers as hull points (calibrated pixel: no vibration, level ship; template
// files named by HullTemplateFileName). This is the exact calibration written into the recording.
StereoRig ScenarioRig(const Scenario& scenario);

}  // namespace lookout
