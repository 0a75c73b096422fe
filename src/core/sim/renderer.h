#pragma once

#include "core/geometry/camera.h"
#include "core/geometry/rig.h"
#include "core/sim/hull_markers.h"
#include "core/sim/scene.h"
#include "core/sim/sea_sky.h"

#include <vector>

#include <opencv2/core.hpp>

namespace lookout {

// What one camera saw of one vessel: the box of the pixels it covers.
struct VesselView {
  bool in_front = false;   // its bounds project into the image, in front of the camera
  int covered_pixels = 0;  // pixels with any sample on it (0 when hull-down or hidden)
  double u_min = 0, v_min = 0, u_max = 0, v_max = 0;  // covered pixel box, pixel-edge coordinates
};

struct RenderedView {
  cv::Mat image;  // CV_8UC3, BGR
  std::vector<VesselView> vessels;
};

// Working images of one render, kept by the caller from frame to frame.
struct RenderScratch {
  cv::Mat radiance;  // CV_32FC3
  cv::Mat noise;     // CV_32FC3
};

// Renders views of a SceneModel through one calibrated camera. Rays through sub-pixel samples
// come from a per-pixel table of undistorted normalised coordinates and their Jacobian, so lens
// distortion costs nothing per frame. Edges (vessels, the sea-sky line) get n x n samples on a
// multi-jittered grid whose 16 x and y offsets are all distinct, so a straight edge lands at its
// true sub-pixel position to 1/(2 n^2) px; the rest of the sea and sky takes one sample.
class ViewRenderer {
 public:
  ViewRenderer(const RigCamera& camera, int supersampling);

  // `camera` is the calibrated camera placed in the world at capture time; `gain` the
  // per-channel sensor gain (RGB); `blur_px` the lens spread; noise is drawn from `noise_seed`.
  // `scratch` holds working images between calls (saves page faults on every frame).
  // `boards` are the own ship's hull markers placed for this capture (or a calibration
  // session's boards); they are drawn over everything else, each over the ones before it, so
  // they come far to near.
  RenderedView Render(const SceneModel& scene, const std::vector<VesselPose>& poses,
                      const Camera& camera, const SeaSkyShader& shader, const Eigen::Vector3f& gain,
                      double blur_px, double noise_sigma, uint64_t noise_seed,
                      const std::vector<PlacedBoard>& boards, RenderScratch* scratch) const;

 private:
  // Paints one hull marker into `radiance` over what is behind it. Pixels that no edge of the
  // board or its checker crosses take one colour; the others take kBoardSamples^2 samples on
  // the same multi-jittered pattern as vessels, denser because markers are small and are the
  // reference of the camera's rotation: a straight edge lands to 1/(2 * 16^2) px.
  void DrawBoard(const PlacedBoard& board, const Camera& camera, const SeaSkyShader& shader,
                 cv::Mat* radiance) const;
  // Normalised ideal coordinates of pixel (u, v) displaced by (du, dv) pixels.
  Eigen::Vector3d CameraRay(int u, int v, float du, float dv) const;

  Intrinsics intrinsics_;
  int n_;                                       // samples per side
  std::vector<Eigen::Vector2f> offsets_;        // n*n sub-pixel offsets in [-0.5, 0.5)
  std::vector<Eigen::Vector2f> board_offsets_;  // the same pattern for hull markers
  std::vector<float> table_;                    // per pixel: x, y, dx/du, dy/du, dx/dv, dy/dv
};

}  // namespace lookout
