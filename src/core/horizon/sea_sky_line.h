#pragma once

#include "core/image/preprocess.h"

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

// Sea-sky line detection (ch. 7.3), then past the dissertation: sub-pixel robust refinement
// and a search band predicted from the previous frames.

// ch. 7.3.5: how the Sobel threshold follows the image contrast.
enum class EdgeThresholdMode {
  kThreeLevel,  // the dissertation's: 25, 50 or 75 by the contrast
  kContinuous,  // beyond it: a fixed share of the contrast, clamped
};

// Robust loss of the final line fit.
enum class RobustLoss { kTukey, kHuber };

struct SeaSkyLineOptions {
  // --- Coarse search (ch. 7.3.2 - 7.3.6), on a copy shrunk by an integer factor ---
  int coarse_width_px = 320;  // the factor is round(width / this), at least 1; [64, 4096]
  // ch. 7.3.4: smoothing of the shrunk copy only (never of the full frame). Bilateral as the
  // dissertation prefers, with a small window: one coarse pixel spans several full ones.
  SmoothingOptions smoothing{Smoothing::kBilateral, 2, 5, 25.0, 1.5};
  bool diagonal_sobel = true;  // Fig. 7-5 (c), (d) besides (a), (b): needed when rolling
  EdgeThresholdMode threshold_mode = EdgeThresholdMode::kThreeLevel;
  // Contrast = grey level at (100 - p) % minus that at p %; 0 is the plain max - min of
  // ch. 7.3.5 (glitter then always makes it 255). [0, 20] %
  double contrast_percentile = 1.0;
  double low_contrast = 176.0;    // three-level: contrast below this -> threshold 25; [1, 255]
  double high_contrast = 240.0;   // ... below this -> 50, else 75; [low_contrast, 255]
  double threshold_ratio = 0.25;  // continuous: threshold = ratio x contrast; (0, 4]
  double min_threshold = 12.0;    // continuous: clamp of the threshold, Sobel units; [1, 1000]
  double max_threshold = 100.0;   // [min_threshold, 1000]
  bool thin_edges = true;  // keep only the vertical maximum of each edge (one row per column)
  // Each edge pixel votes only for θH within this of its own direction (0: for every θH, as
  // the plain Hough transform). [0, 90] deg
  double orientation_tolerance_deg = 10.0;
  double max_theta_deg = 30.0;  // θH in [-max, max] (ch. 7.3.6: ±π/6); (0, 45] deg
  double theta_step_deg = 0.5;  // Hough cell in θH; [0.05, 5] deg
  double rho_step_px = 1.0;     // Hough cell in r, coarse pixels; [0.25, 8]
  double min_edge_share = 0.2;  // fewer edge pixels than this x coarse width: "no edges"; [0, 10]
  double min_hough_coverage = 0.3;  // Hough peak votes / coarse columns crossed; [0, 1]
  // Strongest Hough lines compared by the smoothness above them (beyond ch. 7.3, which takes
  // the strongest: 1). [1, 64]
  int hough_candidates = 24;

  // --- Refinement at full resolution (beyond the dissertation) ---
  bool refine = true;                  // off: the Hough line as it is (to the coarse cell)
  int column_step_px = 0;              // measure every n-th column; 0: about 800 columns; [0, 64]
  int strip_half_width_px = 1;         // columns averaged each side of a measured column; [0, 8]
  double search_half_height_px = 0.0;  // rows searched each side of the Hough line; 0: from
                                       // the coarse cell size; [0, 200]
  double final_half_height_px = 3.0;   // second pass, around the first fit; [1, 50]
  // In each column the topmost gradient peak of at least this share of the column's strongest
  // is taken (the sky is above; 1: always the strongest). (0, 1]
  double first_edge_ratio = 0.3;
  // Take edges of either sign in each column: the line may change sign along its length (the
  // sun's glitter path is brighter than the sky, the rest of the sea darker).
  bool refine_either_sign = true;
  // Skip columns where the image is clipped next to the edge (sun glitter): clipping moves it.
  bool skip_saturated = true;
  int ransac_iterations = 64;        // [0, 10000]
  double inlier_threshold_px = 1.0;  // a column is on the line within this; (0, 20]
  RobustLoss robust_loss = RobustLoss::kTukey;
  double min_scale_px = 0.2;       // floor of the robust scale (MAD); (0, 10]
  double min_inlier_share = 0.35;  // of all columns, else "too few columns"; [0, 1]
  double max_rms_px = 1.5;         // inliers' rms above this: "edges not on a line"; (0, 20]

  // --- Prediction from the previous frames ---
  bool predict = true;                // search a band around the last line first
  double band_half_height_px = 12.0;  // rows each side of the predicted line; [2, 500]
  int max_predicted_frames =
      5;  // frames without a line before the prediction is dropped; [0, 1000]

  // Throws lookout::Error naming the field ("sea_sky_line.<field> must be ..., got ...").
  void Check() const;
};

// One image's sea-sky line, in the original (distorted) image's pixels. θH is positive
// counter-clockwise on screen (v decreases to the right when θH > 0), as HorizonLine's
// theta_deg (geometry/horizon_geometry.h): v = vH - tan θH (u - u0). That is Eq. (7-3) with
// the dissertation's θH, which is measured from u towards v (down), of the opposite sign.
struct SeaSkyLine {
  bool found = false;
  double theta_deg = 0.0;
  double v_px = 0.0;        // row at u = u0 (the camera's principal point column)
  double confidence = 0.0;  // 0..1
  int inliers = 0;          // edge points the refined line rests on
  double rms_px = 0.0;      // their distance to the line
  // A subsample of those edge points (sub-pixel, original image), spread along the line: the
  // true sea-sky line is a conic, visibly curved when it lies far from the image centre, so
  // the attitude is fitted to these rather than to the straight line (ship_attitude.h).
  std::vector<Eigen::Vector2d> support;
  // Why not found, empty when found: "no edges (...)" (uniform, fog), "no long straight edge
  // (...)" (land, fog, only sea), "too few columns on the line (...)" (a ship or land hides
  // it), "edges not on a straight line (...)", "the line leaves the image".
  std::string reason;
};

// Detects the sea-sky line in a sequence of one camera's images. Keeps the last lines to
// predict the search band; Reset() forgets them (a seek, a new recording).
class SeaSkyLineDetector {
 public:
  // u0: the camera's principal point column, where v_px is read.
  explicit SeaSkyLineDetector(double u0);
  // `bgr`: CV_8UC3 (or CV_8UC1 grey). Throws lookout::Error on another type or bad options.
  SeaSkyLine Detect(const cv::Mat& bgr, const SeaSkyLineOptions& options);
  void Reset();
  double u0() const { return u0_; }

 private:
  // A line as v = v_at_u0 + slope (u - u0), image v downwards.
  struct TrackedLine {
    double v_at_u0 = 0.0;
    double slope = 0.0;
    int polarity = 0;  // sign of dv-gradient across it (+1: brighter below)
  };
  SeaSkyLine SearchFullImage(const cv::Mat& image, const SeaSkyLineOptions& options);
  SeaSkyLine SearchBand(const cv::Mat& image, const TrackedLine& predicted, double half_height_px,
                        const SeaSkyLineOptions& options);
  void Remember(const SeaSkyLine& line, int max_predicted_frames);

  double u0_;
  // Prediction state: the last two lines found and the frames since the last one.
  std::optional<TrackedLine> last_, before_last_;
  int frames_since_last_ = 0;
  int last_gap_ = 1;  // frames between before_last_ and last_
  int last_polarity_ = 0;
};

}  // namespace lookout
