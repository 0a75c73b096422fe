#include "core/horizon/hull_points.h"

#include "core/horizon/hull_point_match.h"
#include "core/horizon/hull_rotation.h"
#include "core/util/check.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

namespace lookout {

const ParameterTable<HullPointOptions>& HullPointParameters() {
  using O = HullPointOptions;
  static const ParameterTable<O> table =
      ParameterTable<O>()
          .Double("search_radius_px",
                  "Template search around a hull point's last good position, each way", "px", 1,
                  200, [](O& o) -> double& { return o.search_radius_px; })
          .Double("min_score", "Lowest normalised correlation with the template of a found point",
                  "", 0, 1, [](O& o) -> double& { return o.min_score; })
          .Choice("subpixel",
                  "Sub-pixel method: correlation parabola (Eq. 4-10) or Gauss-Newton on the shift",
                  {"parabola", "gauss_newton"}, [](O& o) -> HullSubPixel& { return o.subpixel; })
          .Int("max_iterations", "Gauss-Newton iterations of the sub-pixel refinement", "", 1, 200,
               [](O& o) -> int& { return o.max_iterations; })
          .Double("outlier_px", "Residual beyond which a point is left out (three or more points)",
                  "px", 0.01, 50, [](O& o) -> double& { return o.outlier_px; })
          .Int("min_points", "Fewer points found: the camera keeps its last good rotation", "", 2,
               64, [](O& o) -> int& { return o.min_points; });
  return table;
}

void HullPointOptions::Check() const {
  CheckParameters(HullPointParameters(), *this, "hull_points.");
}

namespace {

const HullPoint::View& ViewOf(const HullPoint& p, Side side) {
  return side == Side::kLeft ? p.left : p.right;
}

std::string PointLabel(const HullPoint& p, Side side) {
  return "hull point '" + p.name + "' (" + SideName(side) + " camera)";
}

}  // namespace

HullTemplates LoadHullTemplates(const StereoRig& rig, const std::string& rig_dir) {
  HullTemplates templates;
  templates.images.resize(rig.hull_points.size());
  for (size_t k = 0; k < rig.hull_points.size(); ++k) {
    const HullPoint& point = rig.hull_points[k];
    for (Side side : {Side::kLeft, Side::kRight}) {
      const HullPoint::View& view = ViewOf(point, side);
      if (!view.seen) continue;
      LOOKOUT_CHECK(!view.template_file.empty())
          << PointLabel(point, side)
          << ": the rig gives no template file; add one, or remove the view";
      const std::filesystem::path path = rig_dir.empty()
                                             ? std::filesystem::path(view.template_file)
                                             : std::filesystem::path(rig_dir) / view.template_file;
      LOOKOUT_CHECK(std::filesystem::exists(path))
          << path.string() << ": " << PointLabel(point, side)
          << ": template file missing (it is looked for next to the rig file)";
      cv::Mat image;
      try {
        image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
      } catch (const cv::Exception& e) {
        image.release();
      }
      LOOKOUT_CHECK(!image.empty()) << path.string() << ": " << PointLabel(point, side)
                                    << ": template is not a readable image";
      templates.images[k][static_cast<int>(side)] = image;
    }
  }
  return templates;
}

HullPointTracker::HullPointTracker(const StereoRig& rig, const std::string& rig_dir) : rig_(rig) {
  Build(LoadHullTemplates(rig, rig_dir));
}

HullPointTracker::HullPointTracker(const StereoRig& rig, const HullTemplates& templates)
    : rig_(rig) {
  Build(templates);
}

void HullPointTracker::Build(const HullTemplates& templates) {
  LOOKOUT_CHECK(templates.images.size() == rig_.hull_points.size())
      << "hull point templates: " << templates.images.size() << " for " << rig_.hull_points.size()
      << " points";
  for (Side side : {Side::kLeft, Side::kRight}) {
    CameraState& state = cameras_[static_cast<int>(side)];
    const RigCamera& cam = rig_.camera(side);
    const Intrinsics& in = cam.intrinsics;
    std::vector<Eigen::Vector3d> ship_m;
    for (size_t k = 0; k < rig_.hull_points.size(); ++k) {
      const HullPoint& point = rig_.hull_points[k];
      const HullPoint::View& view = ViewOf(point, side);
      if (!view.seen) continue;
      const cv::Mat& image = templates.images[k][static_cast<int>(side)];
      const std::string label = PointLabel(point, side);
      LOOKOUT_CHECK(!image.empty()) << label << ": no template image";
      LOOKOUT_CHECK(image.cols >= 7 && image.rows >= 7 && image.cols <= in.width_px / 2 &&
                    image.rows <= in.height_px / 2)
          << label << ": template is " << image.cols << "x" << image.rows
          << " px; it must be at least 7x7 and at most half the image";
      LOOKOUT_CHECK(view.pixel.allFinite() && view.pixel.x() >= 0 && view.pixel.y() >= 0 &&
                    view.pixel.x() <= in.width_px - 1 && view.pixel.y() <= in.height_px - 1)
          << label << ": calibrated pixel (" << view.pixel.x() << ", " << view.pixel.y()
          << ") lies outside the " << in.width_px << "x" << in.height_px << " image";
      LOOKOUT_CHECK(cam.InShip().Project(point.position_ship_m).has_value())
          << label << ": position_ship_m lies behind the camera";
      View v;
      v.point = k;
      try {
        v.grey = GreyFloat(image);
      } catch (const Error& e) {
        throw Error(label + ": template: " + e.what());
      }
      cv::Scalar mean, sd;
      cv::meanStdDev(v.grey, mean, sd);
      LOOKOUT_CHECK(sd[0] > 1.0) << label << ": template is flat (s.d. " << sd[0]
                                 << " grey levels): nothing to find";
      // The template's pixel (0, 0) lies at round(pixel - (size - 1) / 2) of its image.
      const Eigen::Vector2d origin(std::round(view.pixel.x() - 0.5 * (image.cols - 1)),
                                   std::round(view.pixel.y() - 0.5 * (image.rows - 1)));
      v.in_template = view.pixel - origin;
      state.views.push_back(v);
      ship_m.push_back(point.position_ship_m);
    }
    if (ship_m.size() >= 2) {
      // Degenerate geometry: a 1° turn must move the points by at least a pixel in every
      // direction of φ, or the angles are not determined.
      const double sensitivity = RotationSensitivity(cam, ship_m);
      if (sensitivity < 1.0) {
        std::ostringstream names;
        double spread = 0.0;
        for (size_t i = 0; i < state.views.size(); ++i) {
          const HullPoint& p = rig_.hull_points[state.views[i].point];
          names << (i ? ", " : "") << "'" << p.name << "'";
          for (size_t j = 0; j < i; ++j) {
            spread = std::max(spread, (ViewOf(p, side).pixel -
                                       ViewOf(rig_.hull_points[state.views[j].point], side).pixel)
                                          .norm());
          }
        }
        throw Error(std::string(SideName(side)) + " camera: hull points " + names.str() +
                    " lie too close together (at most " + std::to_string(spread) +
                    " px apart) to fix its rotation: spread them across the image");
      }
    }
  }
  Reset();
}

bool HullPointTracker::enabled() const {
  return cameras_[0].views.size() >= 2 && cameras_[1].views.size() >= 2;
}

void HullPointTracker::Reset() {
  for (Side side : {Side::kLeft, Side::kRight}) {
    CameraState& state = cameras_[static_cast<int>(side)];
    state.last_phi_deg = rig_.camera(side).phi_deg;
    for (View& v : state.views) v.last_px = ViewOf(rig_.hull_points[v.point], side).pixel;
  }
}

std::array<CameraRotation, 2> HullPointTracker::Update(const StereoFrame& frame,
                                                       const HullPointOptions& options) {
  options.Check();
  std::array<CameraRotation, 2> out;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const cv::Mat& image = side == Side::kLeft ? frame.left : frame.right;
    const Intrinsics& in = rig_.camera(side).intrinsics;
    if (cameras_[static_cast<int>(side)].views.empty()) {
      out[static_cast<int>(side)].phi_deg = rig_.camera(side).phi_deg;
      continue;
    }
    LOOKOUT_CHECK(image.cols == in.width_px && image.rows == in.height_px)
        << "hull points: the " << SideName(side) << " image is " << image.cols << "x" << image.rows
        << " px, the rig's camera " << in.width_px << "x" << in.height_px;
    out[static_cast<int>(side)] = UpdateCamera(side, image, options);
  }
  return out;
}

CameraRotation HullPointTracker::UpdateCamera(Side side, const cv::Mat& image,
                                              const HullPointOptions& options) {
  CameraState& state = cameras_[static_cast<int>(side)];
  const RigCamera& cam = rig_.camera(side);
  CameraRotation result;
  result.points.resize(state.views.size());
  std::vector<size_t> found;
  for (size_t i = 0; i < state.views.size(); ++i) {
    const View& v = state.views[i];
    HullPointFix& fix = result.points[i];
    fix.name = rig_.hull_points[v.point].name;
    const TemplateLocation loc = LocateTemplate(image, v.grey, v.last_px - v.in_template, options);
    fix.score = loc.score;
    if (!loc.found) {
      fix.failure = loc.failure;
      continue;
    }
    fix.found = true;
    fix.pixel = loc.origin + v.in_template;
    found.push_back(i);
  }
  // Eq. (7-1), (7-2) with K and T fixed: the rotation from the points in `subset`.
  const auto fit_of = [&](const std::vector<size_t>& subset) {
    std::vector<Eigen::Vector3d> ship_m;
    std::vector<Eigen::Vector2d> pixels;
    for (size_t i : subset) {
      ship_m.push_back(rig_.hull_points[state.views[i].point].position_ship_m);
      pixels.push_back(result.points[i].pixel);
    }
    return FitCameraRotation(cam, ship_m, pixels);
  };
  const auto worst = [](const RotationFit& f) {
    return f.residual_px.empty() ? 0.0
                                 : *std::max_element(f.residual_px.begin(), f.residual_px.end());
  };
  const size_t min_points = static_cast<size_t>(options.min_points);
  std::vector<size_t> used = found;
  RotationFit fit;
  if (found.size() >= min_points) {
    fit = fit_of(found);
    if (fit.ok && worst(fit) > options.outlier_px &&
        found.size() >= std::max<size_t>(3, min_points + 1)) {
      // One outlier at most: the subset without it fits best.
      RotationFit best;
      std::vector<size_t> best_subset;
      for (size_t skip = 0; skip < found.size(); ++skip) {
        std::vector<size_t> subset;
        for (size_t k = 0; k < found.size(); ++k) {
          if (k != skip) subset.push_back(found[k]);
        }
        const RotationFit f = fit_of(subset);
        if (f.ok && (!best.ok || f.rms_px < best.rms_px)) {
          best = f;
          best_subset = subset;
        }
      }
      if (best.ok) {
        fit = best;
        used = best_subset;
      }
    }
  }
  const bool measured = fit.ok && used.size() >= min_points && worst(fit) <= options.outlier_px;
  if (measured) {
    state.last_phi_deg = fit.phi_deg;
    result.measured = true;
  } else {
    result.held = true;
  }
  result.phi_deg = state.last_phi_deg;
  RigCamera now = cam;
  now.phi_deg = state.last_phi_deg;
  const Camera in_ship = now.InShip();
  double sum_sq = 0.0;
  int counted = 0;
  for (size_t i = 0; i < state.views.size(); ++i) {
    HullPointFix& fix = result.points[i];
    const std::optional<Eigen::Vector2d> predicted =
        in_ship.Project(rig_.hull_points[state.views[i].point].position_ship_m);
    fix.used = measured && std::find(used.begin(), used.end(), i) != used.end();
    if (fix.found && predicted) {
      fix.residual_px = (*predicted - fix.pixel).norm();
      if (fix.used || !measured) {
        sum_sq += fix.residual_px * fix.residual_px;
        ++counted;
      }
    }
    if (fix.found && !fix.used) {
      std::ostringstream why;
      if (measured) {
        why << "outlier: " << fix.residual_px << " px from the rotation of the others";
      } else if (found.size() < min_points) {
        why << "too few points found (" << found.size() << " of " << state.views.size() << ")";
      } else {
        why << "the points do not agree on a rotation (worst residual " << worst(fit) << " px)";
      }
      fix.failure = why.str();
    }
    // Where to look next frame: here when it was used, else where the rotation puts it.
    if (fix.used) {
      state.views[i].last_px = fix.pixel;
    } else if (measured && predicted) {
      state.views[i].last_px = *predicted;
    }
  }
  result.rms_px = counted > 0 ? std::sqrt(sum_sq / counted) : 0.0;
  return result;
}

}  // namespace lookout
