#pragma once

#include "core/sim/scenario.h"

#include <Eigen/Core>

namespace lookout {

// Radiance of the sky and the sea along a ray (display-referred RGB, 0..1 and above for glare),
// with haze by Koschmieder's law, sun glitter by the Cox-Munk slope statistics, swell shading,
// clouds and the dip of the horizon. One shader serves one camera at one frame.
class SeaSkyShader {
 public:
  SeaSkyShader(const EnvironmentSpec& env, unsigned seed, int frame, int camera_index,
               double time_s);

  // Background seen from `eye` (world) along unit `dir`; footprint_m is the size of one pixel
  // at a distance of one metre (1 / alpha), used to filter detail finer than a pixel.
  Eigen::Vector3f Shade(const Eigen::Vector3d& eye, const Eigen::Vector3d& dir,
                        double pixel_angle_rad) const;
  // Applies haze to the radiance of an object at distance_m.
  Eigen::Vector3f Haze(const Eigen::Vector3f& radiance, double distance_m) const;
  // Lambert shading of a surface with the given albedo and outward world normal.
  Eigen::Vector3f ShadeSurface(const Eigen::Vector3f& albedo, const Eigen::Vector3d& normal) const;

  const Eigen::Vector3d& sun_dir() const { return sun_dir_; }

 private:
  // direct: seen straight (sun disc, clouds) rather than in a reflection.
  Eigen::Vector3f Sky(const Eigen::Vector3d& dir, bool direct) const;
  Eigen::Vector3f Sea(const Eigen::Vector3d& eye, const Eigen::Vector3d& dir, double distance_m,
                      double pixel_angle_rad) const;

  EnvironmentSpec env_;
  unsigned seed_;
  int frame_;
  int camera_index_;
  double time_s_;
  Eigen::Vector3d sun_dir_;
  double slope_variance_;  // Cox-Munk mean-square slope
  double swell_slope_;     // amplitude of the swell slopes
  struct SwellTrain {
    double wavelength_m, k, dx, dz, phase0;  // phase = k (dx x + dz z) + phase0
  };
  SwellTrain swell_[3];
  double extinction_per_m_;  // Koschmieder: 3.912 / visibility
  Eigen::Vector3f horizon_color_, zenith_color_, sun_color_, water_color_;
};

}  // namespace lookout
