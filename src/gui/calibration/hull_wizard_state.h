#pragma once

#include "core/geometry/rig.h"
#include "core/horizon/hull_points.h"
#include "core/horizon/template_check.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <QString>
#include <opencv2/core.hpp>

namespace lookout::gui {

// A hull point being set up: its ship coordinates and, per camera, where it was clicked and
// whether its template there is distinctive.
struct HullPointDraft {
  std::string name;
  Eigen::Vector3d position_ship_m = Eigen::Vector3d::Zero();
  std::array<std::optional<Eigen::Vector2d>, 2> pixel;  // left, right
  std::array<TemplateDistinctiveness, 2> check;
};

// Shared by the hull points wizard's pages; GUI thread only.
struct HullWizardState {
  QString rig_path;           // the rig the points are added to
  QString recording_dir;      // clicked in, and tracked over
  int frame_index = 0;        // the frame clicked in (templates are cut from it)
  int template_half_px = 10;  // templates are 2 h + 1 px square (HullTemplateRect)
  StereoRig rig;              // as loaded; its hull points are replaced on saving
  std::array<cv::Mat, 2> frame;
  std::vector<HullPointDraft> points;
  int generation = 0;  // bumped when the rig, recording or frame change

  // How many points are clicked in a camera.
  int PlacedIn(Side side) const;
};

// The rig with the drafts as its hull points (views seen where clicked, template files named
// by HullTemplateFileName), and the templates cut from the clicked frame (HullTemplateRect).
StereoRig RigWithHullPoints(const HullWizardState& state);
HullTemplates TemplatesOf(const HullWizardState& state);
// Writes the rig file and the templates next to it; throws lookout::Error naming the file.
void SaveRigWithTemplates(const HullWizardState& state, const std::string& rig_path);

}  // namespace lookout::gui
