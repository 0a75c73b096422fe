#pragma once

#include "core/detect/salient_points.h"
#include "core/geometry/rig.h"
#include "core/image/preprocess.h"
#include "core/image/rectification.h"
#include "core/io/stereo_frame.h"
#include "core/pipeline/frame_result.h"
#include "core/stereo/ssd_matcher.h"

#include <optional>

#include <opencv2/core.hpp>

namespace lookout {

// Which images the SSD search compares (ch. 8.3). Detection always runs on the smoothed left.
enum class MatchStrategy {
  kRawToRaw,            // non-filtered left to non-filtered right (the dissertation's choice)
  kFilteredToRaw,       // filtered left to non-filtered right
  kFilteredToFiltered,  // filtered left to filtered right
};

struct MeasurementOptions {
  DetectionChannel channel = DetectionChannel::kRed;  // ch. 3.2
  SmoothingOptions smoothing;                         // ch. 5, before detection
  MatchStrategy strategy = MatchStrategy::kRawToRaw;
  bool adjust_colors = true;  // Eq. (3-1) on the right image
  int band_top_px = 0;        // rectified rows searched: [top, bottom)
  int band_bottom_px = -1;    // -1: to the bottom of the image
  SalientOptions salient;
  MatchOptions match;
  // Points lower than this above the sea are dropped as sea clutter: swell and wave texture
  // match truly between the views but are not targets. Targets rise above it (at 2 km a
  // 0.07 px disparity error is ~0.4 m of height on a 20 m high rig).
  double min_height_m = 1.5;
  // Use the sea behind each point: an object stands in front of it, so its disparity is at
  // least the sea's there (raised for min_height_m), and rows whose sea is nearer than
  // match.min_range_m everywhere hold no target and are not searched.
  bool bound_by_sea = true;
  // Smooth for detection only within this many degrees of the sea-sky line, where distant
  // targets sit and glitter is worst (the fast edge-preserving path); 0: the whole band.
  double smooth_within_deg = 3.0;
  // Throws lookout::Error naming the bad field.
  void Check() const;
};

// Keys, descriptions, units and ranges of MeasurementOptions, the stages' tables nested
// under smoothing., salient. and match. (GUIDE §2); options files use the same keys.
const ParameterTable<MeasurementOptions>& MeasurementParameters();

// How the rig lay at capture (ch. 7.2): own ship's attitude, and each camera's rotation to
// the ship when hull points measured it for this frame (otherwise the calibration's).
struct RigPose {
  Attitude attitude;
  std::optional<Eigen::Vector3d> phi_deg[2];  // φx, φy, φz (Eq. 7-2) per Side
};

// The measurement chain of ch. 3, 4, 5 and 8 for one rig: rectification, colour adjustment,
// channel and smoothing, salient points, SSD matching with reverse check and sub-pixel
// refinement, triangulation (Eq. 3-5) into the world frame. Holds the rectification maps and
// working images; one instance per worker thread.
//
// The left image is rectified on every row of the band (detection scans them all); the right
// one only on the rows that matching reads: those of the salient points it searches (ch. 3.4:
// something to search, not saturated), which in sun glitter are a tenth of the band. The
// frame's right image is kept (shared, not copied) so that MeasurePoint can rectify more rows
// later; sources must not write into a frame's images once they have handed it on.
class StereoMeasurement {
 public:
  explicit StereoMeasurement(const StereoRig& rig);

  const StereoRectification& rectification() const { return rectification_; }

  FrameResult Measure(const StereoFrame& frame, const RigPose& pose,
                      const MeasurementOptions& options);
  FrameResult Measure(const StereoFrame& frame, const Attitude& attitude,
                      const MeasurementOptions& options) {
    return Measure(frame, RigPose{attitude, {}}, options);
  }

  // The last frame's rectified left image (colour) and the rows of it that were rectified.
  const cv::Mat& left_rectified() const { return view_[0].rectified; }
  const cv::Range& rectified_rows() const { return last_rows_; }

  // Measures one point of the last frame's rectified left image by SSD matching (ch. 3.4, a
  // manually picked point): no salient-point or row-support requirement and no sea bound,
  // but the reverse, flatness and ambiguity checks of `options.match`. Nothing when the
  // point is outside the rectified rows or does not match.
  std::optional<MeasuredPoint> MeasurePoint(const Eigen::Vector2d& rect_px,
                                            const MeasurementOptions& options);

 private:
  // Where the sea is, for the attitude of one frame.
  struct SeaView {
    Camera left;                   // the rectified left view, placed in the world
    Eigen::Vector3d center_world;  // the rectified frame's origin, midway between the cameras
  };
  // Disparity of the sea seen through a rectified left pixel (0 where the ray sees sky).
  double SeaDisparity(const SeaView& sea, double u, double v) const;
  // Bottom of the rows searched: the option, raised past rows whose sea is too near.
  int SearchBottom(const SeaView& sea, const MeasurementOptions& options) const;
  // Rows of the band `rows` to smooth for detection: those near the sea-sky line.
  cv::Range SmoothingRows(const SeaView& sea, const MeasurementOptions& options,
                          const cv::Range& rows) const;

  // Rectifies rows `image_rows` (whole-image rows, clipped to the rows read) of one camera's
  // colour image that are not yet, the right one colour-adjusted by Eq. (3-1) when the
  // frame's options ask for it.
  void RectifyRows(Side side, const cv::Range& image_rows);
  // The right image's rows that MatchPlanned reads for `plans` (points in band rows).
  void RectifySearchedRows(const std::vector<PointSearch>& plans,
                           const std::vector<SalientPoint>& points, int half);

  // The 3D point of a match in whole-image rectified coordinates, with range and bearing.
  MeasuredPoint Locate(const StereoMatch& match, const Eigen::Matrix3d& world_from_ship) const;

  StereoRectification rectification_;
  Eigen::Matrix3d calibrated_camera_from_ship_[2];
  Eigen::Vector3d left_position_ship_m_;
  double height_m_ = 0.0;
  // One camera's colour image of the last frame, rectified row by row as the stages need it.
  struct LazyView {
    cv::Mat original;  // the frame's image (shared)
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    cv::Mat rectified;  // full size, reused from frame to frame; rows not done are stale
    std::vector<char> done;
    cv::Mat table;  // Eq. (3-1)'s tables (right camera; empty: no adjustment)
  };
  LazyView view_[2];
  // The last frame, for MeasurePoint: the images matched (views of the rows read) and pose.
  cv::Mat last_left_match_, last_right_match_;
  cv::Range last_rows_{0, 0};
  Eigen::Matrix3d last_world_from_ship_ = Eigen::Matrix3d::Identity();
};

}  // namespace lookout
