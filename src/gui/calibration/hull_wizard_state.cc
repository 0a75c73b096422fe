#include "gui/calibration/hull_wizard_state.h"

#include "core/geometry/rig_io.h"
#include "core/sim/hull_markers.h"
#include "core/util/check.h"

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

namespace lookout::gui {

int HullWizardState::PlacedIn(Side side) const {
  int n = 0;
  for (const HullPointDraft& p : points) n += p.pixel[static_cast<int>(side)].has_value();
  return n;
}

StereoRig RigWithHullPoints(const HullWizardState& state) {
  StereoRig rig = state.rig;
  rig.hull_points.clear();
  for (const HullPointDraft& draft : state.points) {
    HullPoint point;
    point.name = draft.name;
    point.position_ship_m = draft.position_ship_m;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const std::optional<Eigen::Vector2d>& px = draft.pixel[static_cast<int>(side)];
      if (!px) continue;
      HullPoint::View& view = side == Side::kLeft ? point.left : point.right;
      view.seen = true;
      view.pixel = *px;
      view.template_file = HullTemplateFileName(draft.name, side);
    }
    if (point.left.seen || point.right.seen) rig.hull_points.push_back(point);
  }
  return rig;
}

HullTemplates TemplatesOf(const HullWizardState& state) {
  HullTemplates templates;
  for (const HullPointDraft& draft : state.points) {
    if (!draft.pixel[0] && !draft.pixel[1]) continue;
    std::array<cv::Mat, 2> images;
    for (int s = 0; s < 2; ++s) {
      if (!draft.pixel[s]) continue;
      const cv::Rect rect = HullTemplateRect(*draft.pixel[s], state.template_half_px);
      const cv::Mat& frame = state.frame[s];
      LOOKOUT_CHECK((rect & cv::Rect(0, 0, frame.cols, frame.rows)) == rect)
          << "hull point '" << draft.name << "': its template runs off the "
          << SideName(static_cast<Side>(s)) << " image; pick a point farther from the edge";
      images[s] = frame(rect).clone();
    }
    templates.images.push_back(images);
  }
  return templates;
}

void SaveRigWithTemplates(const HullWizardState& state, const std::string& rig_path) {
  const StereoRig rig = RigWithHullPoints(state);
  const HullTemplates templates = TemplatesOf(state);
  const std::filesystem::path dir = std::filesystem::path(rig_path).parent_path();
  for (size_t k = 0; k < rig.hull_points.size(); ++k) {
    for (Side side : {Side::kLeft, Side::kRight}) {
      const HullPoint& p = rig.hull_points[k];
      const HullPoint::View& view = side == Side::kLeft ? p.left : p.right;
      if (!view.seen) continue;
      const std::string file = (dir / view.template_file).string();
      LOOKOUT_CHECK(cv::imwrite(file, templates.images[k][static_cast<int>(side)]))
          << file << ": cannot write the template";
    }
  }
  SaveRig(rig, rig_path);
}

}  // namespace lookout::gui
