#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace lookout {

// A point with surveyed 3D coordinates and where one camera sees it (ch. 2.5): the input of
// the DLT. Coordinates are in the frame the camera is calibrated in (the ship frame when the
// ship lies still: X starboard, Y up, Z ahead).
struct SurveyedPoint {
  std::string name;  // "" in files without a name column; then "#<row>"
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

// Reads a CSV with a header naming the columns x_m,y_m,z_m,u_px,v_px (any order, an optional
// name column, other columns ignored, '#' comment lines). Throws lookout::Error naming the file,
// the line and the column.
std::vector<SurveyedPoint> LoadSurveyedPoints(const std::string& path);
std::vector<SurveyedPoint> ParseSurveyedPoints(const std::string& csv_text,
                                               const std::string& file_label);
// A survey without pixels (name,x_m,y_m,z_m, as a surveyor hands it over): the wizards click
// the pixels. Pixels are left zero. Same rules and messages as LoadSurveyedPoints.
std::vector<SurveyedPoint> LoadSurvey(const std::string& path);
std::vector<SurveyedPoint> ParseSurvey(const std::string& csv_text, const std::string& file_label);
void SaveSurveyedPoints(const std::vector<SurveyedPoint>& points, const std::string& path);

// Throws lookout::Error with what is wrong and what to do when the points cannot determine a
// camera: fewer than `min_points`, a NaN or infinite value, two points at the same position,
// or all points in one plane (or on one line). `what` names the set in the message.
void CheckPointSet(const std::vector<SurveyedPoint>& points, int min_points,
                   const std::string& what);

}  // namespace lookout
