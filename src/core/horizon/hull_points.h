#pragma once

#include "core/geometry/rig.h"
#include "core/io/stereo_frame.h"
#include "core/util/parameters.h"

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

// Hull reference points (ch. 7.2.2): stable marks on the own ship found in every frame, from
// which each camera's rotation to the ship is re-estimated with K and T fixed (Eq. 7-1, 7-2).
//
// Templates: each seen view of a hull point has an image patch cut from a calibration image of
// that camera (any size of at least 7 x 7 px; 8- or 16-bit, grey or BGR). Its pixel (0, 0) lies
// at round(pixel - (size - 1) / 2) of that image per axis, `pixel` being the view's calibrated
// pixel; so the point sits at the patch's centre to within half a pixel. The patch should
// show only the mark itself (no sea or sky, which change from frame to frame).

enum class HullSubPixel {
  kParabola,     // Eq. (4-10) on the correlation peak, per axis
  kGaussNewton,  // then Gauss-Newton on the 2-D shift, gain and offset (windowed sinc)
};

struct HullPointOptions {
  // Template search around the point's last good position, each way.
  double search_radius_px = 10.0;
  // A point whose normalised correlation with its template is lower is not found.
  double min_score = 0.8;
  HullSubPixel subpixel = HullSubPixel::kGaussNewton;
  int max_iterations = 20;  // Gauss-Newton iterations of the sub-pixel refinement
  // With three or more points, one whose residual against the rotation of the others exceeds
  // this is left out; a fit still worse than this keeps the last good rotation.
  double outlier_px = 0.5;
  // Fewer points found in a camera: its last good rotation is kept (held).
  int min_points = 2;
  // Throws lookout::Error naming the field ("hull_points.min_score must be in ...").
  void Check() const;
};

// Keys, descriptions, units and ranges of HullPointOptions (GUIDE §2).
const ParameterTable<HullPointOptions>& HullPointParameters();

struct HullPointFix {
  std::string name;
  bool found = false;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // original image, sub-pixel
  double score = 0.0;                               // template match score
  double residual_px = 0.0;                         // against the re-estimated rotation
  bool used = false;    // entered the rotation fit (found and not an outlier)
  std::string failure;  // why it was not found or not used; empty otherwise
};

// One camera's rotation to the ship for one frame.
struct CameraRotation {
  bool measured = false;  // re-estimated from this frame's points
  bool held = false;      // too few points: the last good rotation is kept
  // phi_deg is this frame's rotation (measured or held); otherwise use the calibration's.
  bool has_phi() const { return measured || held; }
  Eigen::Vector3d phi_deg = Eigen::Vector3d::Zero();  // φx, φy, φz (Eq. 7-2)
  double rms_px = 0.0;                                // of the used points' residuals
  std::vector<HullPointFix> points;  // the camera's hull points, in the rig's order
};

// Template images of a rig's hull points: images[k][side] for rig.hull_points[k] (left 0,
// right 1); empty where the point is not seen from that camera.
struct HullTemplates {
  std::vector<std::array<cv::Mat, 2>> images;
};

// Reads the template files of `rig`'s hull points, relative to `rig_dir` (the rig file's
// folder; empty: as written). Throws lookout::Error naming the file, point and camera when one
// is missing or unreadable.
HullTemplates LoadHullTemplates(const StereoRig& rig, const std::string& rig_dir);

class HullPointTracker {
 public:
  // `rig` with hull points; their templates are read from `rig_dir` (LoadHullTemplates).
  // Throws lookout::Error naming the point and camera when a template is missing or unusable,
  // and naming the camera when its points are too close together to fix its rotation.
  explicit HullPointTracker(const StereoRig& rig, const std::string& rig_dir = "");
  // The same with the templates already in memory.
  HullPointTracker(const StereoRig& rig, const HullTemplates& templates);

  bool enabled() const;  // at least two usable points in each camera
  // Finds each camera's points near their last good positions and re-estimates its φ from
  // them (Gauss-Newton on the reprojection error, Eq. 7-1, from the calibrated φ). A camera
  // with fewer than two usable points is not measured and keeps its calibrated φ. Throws
  // lookout::Error when an image does not have the rig's size. Index by Side.
  std::array<CameraRotation, 2> Update(const StereoFrame& frame, const HullPointOptions& options);
  // Forgets the last good positions and rotations (after a seek).
  void Reset();

 private:
  struct View {
    size_t point = 0;             // into rig_.hull_points
    cv::Mat grey;                 // template, CV_32F
    Eigen::Vector2d in_template;  // the point inside the template
    Eigen::Vector2d last_px;      // last good position in the image
  };
  struct CameraState {
    std::vector<View> views;
    Eigen::Vector3d last_phi_deg = Eigen::Vector3d::Zero();
  };

  void Build(const HullTemplates& templates);
  CameraRotation UpdateCamera(Side side, const cv::Mat& image, const HullPointOptions& options);

  StereoRig rig_;
  std::array<CameraState, 2> cameras_;
};

}  // namespace lookout
