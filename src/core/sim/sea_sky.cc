#include "core/sim/sea_sky.h"

#include "core/geometry/earth.h"
#include "core/geometry/rotation.h"
#include "core/sim/scene.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace lookout {
namespace {

// Wind speed (m/s) typical of each Douglas sea state, for the Cox-Munk slope variance.
constexpr double kWindForSeaState[10] = {0.5, 2.0, 4.0, 6.0, 8.5, 11.0, 14.0, 18.0, 22.0, 26.0};
constexpr double kSunRadiusRad = 0.00465;

float Smooth(float t) { return t * t * (3.0f - 2.0f * t); }

// Value noise on a lattice, smooth, in [0, 1].
float ValueNoise(double x, double y, unsigned seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float tx = Smooth(static_cast<float>(x - fx)), ty = Smooth(static_cast<float>(y - fy));
  // One cheap integer hash per lattice node: this runs 16 times per cloudy sky pixel.
  auto at = [seed](int i, int j) {
    uint32_t h = static_cast<uint32_t>(i) * 73856093u ^ static_cast<uint32_t>(j) * 19349663u ^ seed;
    h ^= h >> 15;
    h *= 0x2c1b3c6dU;
    h ^= h >> 12;
    h *= 0x297a2d39U;
    h ^= h >> 15;
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
  };
  const float a = at(ix, iy), b = at(ix + 1, iy), c = at(ix, iy + 1), d = at(ix + 1, iy + 1);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

float Fbm(double x, double y, unsigned seed, int octaves) {
  float sum = 0.0f, amp = 0.5f;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * ValueNoise(x, y, seed + static_cast<unsigned>(o) * 101u);
    x *= 2.03;
    y *= 2.03;
    amp *= 0.5f;
  }
  return sum / (1.0f - amp * 2.0f + 1e-6f);
}

}  // namespace

SeaSkyShader::SeaSkyShader(const EnvironmentSpec& env, unsigned seed, int frame, int camera_index,
                           double time_s)
    : env_(env), seed_(seed), frame_(frame), camera_index_(camera_index), time_s_(time_s) {
  const double el = DegToRad(env.sun_elevation_deg), az = DegToRad(env.sun_azimuth_deg);
  sun_dir_ =
      Eigen::Vector3d(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  const double wind = kWindForSeaState[std::clamp(env.sea_state, 0, 9)];
  slope_variance_ = 0.003 + 0.00512 * wind;
  swell_slope_ = 0.012 * env.sea_state;
  constexpr double kWavelength[3] = {70.0, 43.0, 23.0};
  constexpr double kDirection[3] = {0.3, 1.1, -0.6};
  for (int i = 0; i < 3; ++i) {
    const double k = 2.0 * M_PI / kWavelength[i];
    const double omega = std::sqrt(9.81 * k);  // deep-water dispersion
    swell_[i] = {kWavelength[i], k, std::sin(kDirection[i]), std::cos(kDirection[i]),
                 -omega * time_s + i * 1.7};
  }
  extinction_per_m_ = 3.912 / (env.haze_visibility_km * 1000.0);
  // Haze whitens the horizon; a low sun warms it.
  const float haze = static_cast<float>(std::clamp(8.0 / env.haze_visibility_km, 0.0, 1.0));
  const float warm = static_cast<float>(std::clamp(1.0 - env.sun_elevation_deg / 25.0, 0.0, 1.0));
  horizon_color_ =
      Eigen::Vector3f(0.74f + 0.1f * warm, 0.8f, 0.86f - 0.1f * warm) * (0.95f + 0.05f * haze);
  zenith_color_ =
      Eigen::Vector3f(0.22f, 0.42f, 0.78f) * (1.0f - haze) + horizon_color_ * haze * 0.9f;
  sun_color_ = Eigen::Vector3f(1.0f, 0.96f - 0.15f * warm, 0.88f - 0.3f * warm);
  water_color_ = Eigen::Vector3f(0.03f, 0.1f, 0.14f);
  if (env.sun_elevation_deg < 0.0) {  // dusk: everything dimmer
    const float dim = static_cast<float>(std::max(0.15, 1.0 + env.sun_elevation_deg / 10.0));
    horizon_color_ *= dim;
    zenith_color_ *= dim;
    sun_color_ *= dim;
  }
}

Eigen::Vector3f SeaSkyShader::Sky(const Eigen::Vector3d& dir, bool direct) const {
  // sin(elevation) stands for the elevation: close enough for a gradient, and smooth at the
  // horizon (no kink for the horizon detector to lock onto).
  const double elevation = dir.y();
  const float k = static_cast<float>(1.0 - std::exp(-std::max(0.0, elevation) / 0.3));
  Eigen::Vector3f sky = horizon_color_ * (1.0f - k) + zenith_color_ * k;
  // Glow around the sun, negligible beyond 1.5 rad.
  const double cos_sun = dir.dot(sun_dir_);
  if (cos_sun > 0.07) {
    // acos by its small-angle form: exact at the sun, 10 % long at 90 deg, where the glow is faint.
    const double angle = std::sqrt(2.0 * (1.0 - std::min(cos_sun, 1.0)));
    sky += sun_color_ *
           static_cast<float>(0.25 * std::exp(-angle / 0.25) + 0.6 * std::exp(-angle / 0.03));
    if (direct && angle < kSunRadiusRad) sky += sun_color_ * 20.0f;
  }
  // Reflections skip the clouds: the waves blur them to the mean sky anyway.
  if (direct && env_.clouds > 0.0 && dir.y() > 0.002) {
    // A cloud deck 1500 m up, drifting slowly; thinner towards the horizon by perspective.
    const double reach = 1500.0 / dir.y();
    const double cx = (dir.x() * reach + 3.0 * time_s_) / 900.0, cz = dir.z() * reach / 900.0;
    const float n = Fbm(cx, cz, seed_ * 31u + 5u, 3);
    const float cover = static_cast<float>(env_.clouds);
    float density = std::clamp((n - (1.0f - cover)) / 0.25f, 0.0f, 1.0f);
    density *= static_cast<float>(std::clamp(elevation / 0.05, 0.0, 1.0));
    const Eigen::Vector3f cloud = Eigen::Vector3f(0.93f, 0.93f, 0.95f) * (0.75f + 0.25f * n);
    sky = sky * (1.0f - density) + cloud * density;
  }
  return sky;
}

Eigen::Vector3f SeaSkyShader::Haze(const Eigen::Vector3f& radiance, double distance_m) const {
  // Koschmieder's law. The air in front of the dark sea glows a little less than the sky at
  // the horizon (it is lit from a dark lower half-space), so the sea-sky line keeps contrast.
  const float transmission = static_cast<float>(std::exp(-extinction_per_m_ * distance_m));
  return radiance * transmission + horizon_color_ * (0.9f * (1.0f - transmission));
}

Eigen::Vector3f SeaSkyShader::ShadeSurface(const Eigen::Vector3f& albedo,
                                           const Eigen::Vector3d& normal) const {
  const float sun = static_cast<float>(std::max(0.0, normal.dot(sun_dir_)));
  const float sky = static_cast<float>(0.5 + 0.5 * normal.y());
  const Eigen::Vector3f light = sun_color_ * (0.75f * sun) + horizon_color_ * (0.35f * sky + 0.1f);
  return albedo.cwiseProduct(light);
}

Eigen::Vector3f SeaSkyShader::Sea(const Eigen::Vector3d& eye, const Eigen::Vector3d& dir,
                                  double distance_m, double pixel_angle_rad) const {
  const Eigen::Vector3d point = eye + distance_m * dir;
  const Eigen::Vector3d up = LocalUp(point);
  const double footprint_m = distance_m * pixel_angle_rad;
  // Swell: three long-crested trains; their slope tilts the normal (no height change).
  double sx = 0.0, sz = 0.0;
  if (swell_slope_ > 0.0) {
    for (int i = 0; i < 3; ++i) {
      const SwellTrain& w = swell_[i];
      const double phase = w.k * (w.dx * point.x() + w.dz * point.z()) + w.phase0;
      // Filter trains shorter than two pixels' footprint: they would only alias.
      const double ratio = footprint_m / (0.5 * w.wavelength_m);
      const double keep = ratio < 0.03 ? 1.0 : std::exp(-ratio * ratio);
      const double a = swell_slope_ * keep / (i + 1.0);
      const double dx = w.dx, dz = w.dz;
      sx += a * dx * std::cos(phase);
      sz += a * dz * std::cos(phase);
    }
  }
  Eigen::Vector3d normal = (up - Eigen::Vector3d(sx, 0.0, sz)).normalized();
  const double cos_view = std::clamp(-dir.dot(normal), 1e-4, 1.0);
  const double m = 1.0 - cos_view, m2 = m * m;
  const double fresnel = env_.sea_reflection * (0.02 + 0.98 * m2 * m2 * m);  // Schlick
  Eigen::Vector3d reflected = dir + 2.0 * cos_view * normal;
  if (reflected.y() < 0.0) reflected.y() = 0.0;
  Eigen::Vector3f sea = water_color_ * static_cast<float>(1.0 - fresnel) +
                        Sky(reflected.normalized(), false) * static_cast<float>(fresnel);

  if (env_.glitter > 0.0 && sun_dir_.y() > 0.0) {
    // Facet normal that mirrors the sun into this camera, and its slope (Cox-Munk).
    const Eigen::Vector3d h = (sun_dir_ - dir).normalized();
    const double cos_beta = std::max(1e-3, h.dot(up));
    const double tan2 = (1.0 - cos_beta * cos_beta) / (cos_beta * cos_beta);
    const double pdf = tan2 < 25.0 * slope_variance_
                           ? std::exp(-tan2 / slope_variance_) / (M_PI * slope_variance_)
                           : 0.0;
    const double cb2 = cos_beta * cos_beta;
    const double expected = env_.glitter * 0.02 * pdf / (4.0 * cos_view * cb2 * cb2);
    // Sparkle: the pixel sees glints of single facets, a Poisson count with that mean
    // brightness; cells are fixed on the sea, drawn anew per frame and per camera (at these
    // ranges the baseline spans more than the sun's disc, so the views glint independently).
    // A facet mirroring the sun outshines the sky many times: glints saturate the sensor even
    // after the lens has spread them over a few pixels.
    constexpr double kGlint = 4.0;
    if (expected < 1e-6) return Haze(sea, distance_m);
    // Cells come in power-of-two sizes near the pixel footprint so that they stay fixed on the
    // sea while a pixel looks at about one of them.
    const int level = std::max(0, static_cast<int>(std::ceil(std::log2(footprint_m / 0.3))));
    const double cell_m = 0.3 * std::ldexp(1.0, level);
    const auto cx = static_cast<unsigned>(static_cast<int>(std::floor(point.x() / cell_m)));
    const auto cz = static_cast<unsigned>(static_cast<int>(std::floor(point.z() / cell_m)));
    const unsigned cell = cx * 2654435761u ^ (cz + 0x9e37u * static_cast<unsigned>(level));
    const double lambda = std::min(expected / kGlint, 20.0);
    const double u = HashUniform(cell, static_cast<unsigned>(frame_),
                                 seed_ + 97u * static_cast<unsigned>(camera_index_), 5u);
    if (u < 1.0 - std::exp(-lambda)) {
      const double v = HashUniform(cell, cz, static_cast<unsigned>(frame_), seed_ + 3u);
      sea += sun_color_ * static_cast<float>(kGlint * (0.4 + 0.8 * v) * std::max(1.0, lambda));
    }
  }
  return Haze(sea, distance_m);
}

Eigen::Vector3f SeaSkyShader::Shade(const Eigen::Vector3d& eye, const Eigen::Vector3d& dir,
                                    double pixel_angle_rad) const {
  if (const std::optional<double> t = IntersectSea(eye, dir)) {
    return Sea(eye, dir, *t, pixel_angle_rad);
  }
  return Sky(dir, true);
}

}  // namespace lookout
