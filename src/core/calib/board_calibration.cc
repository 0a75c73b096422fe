#include "core/calib/board_calibration.h"

#include "core/util/check.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

namespace lookout {
namespace {

struct ViewPoints {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  std::vector<int> view_index;  // into the views given
};

ViewPoints UsableViews(const std::vector<BoardView>& views, const BoardSpec& board) {
  const std::vector<cv::Point3f> all = board.ObjectPoints();
  ViewPoints vp;
  for (int i = 0; i < static_cast<int>(views.size()); ++i) {
    const BoardView& v = views[i];
    if (!v.found || v.rejected) continue;
    std::vector<cv::Point3f> obj;
    for (int id : v.ids) obj.push_back(all.at(id));
    vp.object.push_back(obj);
    vp.image.push_back(v.corners);
    vp.view_index.push_back(i);
  }
  return vp;
}

int CalibrationFlags(const BoardCalibrationOptions& o) {
  int flags = 0;
  if (!o.estimate_k3) flags |= cv::CALIB_FIX_K3;
  if (!o.estimate_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  return flags;
}

Intrinsics IntrinsicsOf(const cv::Mat& k, cv::Size size) {
  Intrinsics in;
  in.alpha_u = k.at<double>(0, 0);
  in.beta = k.at<double>(0, 1);
  in.u0 = k.at<double>(0, 2);
  in.alpha_v = k.at<double>(1, 1);
  in.v0 = k.at<double>(1, 2);
  in.width_px = size.width;
  in.height_px = size.height;
  return in;
}

Distortion DistortionOf(const cv::Mat& d) {
  Distortion out;
  out.model = DistortionModel::kOpenCV;
  const auto at = [&d](int i) { return i < static_cast<int>(d.total()) ? d.at<double>(i) : 0.0; };
  out.k1 = at(0);
  out.k2 = at(1);
  out.p1 = at(2);
  out.p2 = at(3);
  out.k3 = at(4);
  return out;
}

cv::Mat KOf(const Intrinsics& in) {
  return (cv::Mat_<double>(3, 3) << in.alpha_u, in.beta, in.u0, 0, in.alpha_v, in.v0, 0, 0, 1);
}

cv::Mat CoefficientsOf(const Distortion& d) {
  return (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
}

void RequireViews(int usable, int given, int min_views, const std::string& what) {
  if (usable >= min_views) return;
  if (usable == 0) {
    throw Error(what + ": the board was not found in any of the " + std::to_string(given) +
                " images: check the board size (inner corners, e.g. 9x6) and that the whole "
                "board is in view");
  }
  throw Error(what + ": the board was found in only " + std::to_string(usable) + " of " +
              std::to_string(given) + " images, at least " + std::to_string(min_views) +
              " are needed: add views of the board at different angles");
}

}  // namespace

void BoardCalibrationOptions::Check() const {
  LOOKOUT_CHECK(reject_view_px > 0) << "reject_view_px must be positive";
  LOOKOUT_CHECK(reject_view_factor >= 1) << "reject_view_factor must be >= 1";
  LOOKOUT_CHECK(min_views >= 2) << "min_views must be >= 2";
}

BoardCalibration CalibrateBoard(std::vector<BoardView> views, const BoardSpec& board,
                                cv::Size image_size, const BoardCalibrationOptions& options) {
  options.Check();
  board.Check();
  LOOKOUT_CHECK(image_size.area() > 0) << "board calibration: the image size is empty";
  BoardCalibration out;
  // Calibrate, reject the views that fit much worse than the rest, and calibrate again.
  for (int round = 0; round < 4; ++round) {
    const ViewPoints vp = UsableViews(views, board);
    RequireViews(static_cast<int>(vp.object.size()), static_cast<int>(views.size()),
                 options.min_views, "board calibration");
    cv::Mat k, d, per_view;
    std::vector<cv::Mat> rvecs, tvecs;
    out.rms_px =
        cv::calibrateCamera(vp.object, vp.image, image_size, k, d, rvecs, tvecs, cv::noArray(),
                            cv::noArray(), per_view, CalibrationFlags(options));
    out.intrinsics = IntrinsicsOf(k, image_size);
    out.distortion = DistortionOf(d);
    out.views_used = static_cast<int>(vp.object.size());
    const double bound = std::max(options.reject_view_px, options.reject_view_factor * out.rms_px);
    int rejected = 0;
    for (size_t i = 0; i < vp.view_index.size(); ++i) {
      BoardView& v = views[vp.view_index[i]];
      v.rms_px = per_view.at<double>(static_cast<int>(i));
      if (v.rms_px > bound && out.views_used - rejected > options.min_views) {
        v.rejected = true;
        v.reason = "rejected: RMS " + std::to_string(v.rms_px) + " px";
        ++rejected;
      }
    }
    if (rejected == 0) break;
  }
  out.views = std::move(views);
  return out;
}

StereoBoardCalibration CalibrateStereoBoard(const std::vector<BoardView>& left,
                                            const std::vector<BoardView>& right,
                                            const BoardSpec& board, cv::Size image_size,
                                            const BoardCalibrationOptions& options) {
  if (left.size() != right.size()) {
    throw Error("stereo board calibration: " + std::to_string(left.size()) + " left and " +
                std::to_string(right.size()) +
                " right images: give the same number, taken at the same instants, in the same "
                "order");
  }
  StereoBoardCalibration out;
  out.left = CalibrateBoard(left, board, image_size, options);
  out.right = CalibrateBoard(right, board, image_size, options);
  // Pairs: the board found in both views of an instant with the same corners.
  const std::vector<cv::Point3f> all = board.ObjectPoints();
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image_l, image_r;
  for (size_t i = 0; i < left.size(); ++i) {
    const BoardView& l = out.left.views[i];
    const BoardView& r = out.right.views[i];
    if (!l.found || !r.found || l.rejected || r.rejected) continue;
    std::vector<cv::Point3f> obj;
    std::vector<cv::Point2f> pl, pr;
    for (size_t a = 0; a < l.ids.size(); ++a) {
      const auto b = std::find(r.ids.begin(), r.ids.end(), l.ids[a]);
      if (b == r.ids.end()) continue;
      obj.push_back(all.at(l.ids[a]));
      pl.push_back(l.corners[a]);
      pr.push_back(r.corners[b - r.ids.begin()]);
    }
    if (obj.size() < 6) continue;
    object.push_back(obj);
    image_l.push_back(pl);
    image_r.push_back(pr);
  }
  RequireViews(static_cast<int>(object.size()), static_cast<int>(left.size()), options.min_views,
               "stereo board calibration (pairs with the board in both images)");
  cv::Mat kl = KOf(out.left.intrinsics), dl = CoefficientsOf(out.left.distortion);
  cv::Mat kr = KOf(out.right.intrinsics), dr = CoefficientsOf(out.right.distortion);
  cv::Mat r, t, e, f;
  out.rms_px = cv::stereoCalibrate(object, image_l, image_r, kl, dl, kr, dr, image_size, r, t, e, f,
                                   cv::CALIB_FIX_INTRINSIC);
  for (int i = 0; i < 3; ++i) {
    out.left_in_right_m(i) = t.at<double>(i);
    for (int j = 0; j < 3; ++j) out.right_from_left(i, j) = r.at<double>(i, j);
  }
  out.baseline_m = out.left_in_right_m.norm();
  out.pairs_used = static_cast<int>(object.size());
  return out;
}

}  // namespace lookout
