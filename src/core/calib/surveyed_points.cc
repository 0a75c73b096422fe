#include "core/calib/surveyed_points.h"

#include "core/util/check.h"
#include "core/util/number_text.h"
#include "core/util/untrusted_text.h"
#include "core/util/yaml_fields.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Dense>

namespace lookout {
namespace {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    const size_t b = cell.find_first_not_of(" \t\r");
    const size_t e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

bool IsBlankOrComment(const std::string& line) {
  const size_t b = line.find_first_not_of(" \t\r");
  return b == std::string::npos || line[b] == '#';
}

// Points from a CSV whose header names the columns; pixels read when `with_pixels`.
std::vector<SurveyedPoint> ParsePointTable(const std::string& csv_text,
                                           const std::string& file_label, bool with_pixels) {
  std::stringstream in(csv_text);
  std::string line;
  int line_no = 0;
  std::map<std::string, int> column;
  while (std::getline(in, line)) {
    ++line_no;
    if (IsBlankOrComment(line)) continue;
    const std::vector<std::string> header = SplitCsvLine(line);
    for (int i = 0; i < static_cast<int>(header.size()); ++i) column[header[i]] = i;
    break;
  }
  const char* required[] = {"x_m", "y_m", "z_m", "u_px", "v_px"};
  const int columns = with_pixels ? 5 : 3;
  for (int k = 0; k < columns; ++k) {
    if (!column.count(required[k])) {
      throw Error(file_label + ": column '" + required[k] + "' missing (the header must name " +
                  (with_pixels ? "x_m,y_m,z_m,u_px,v_px" : "x_m,y_m,z_m") + "; name is optional)");
    }
  }
  const int name_col = column.count("name") ? column["name"] : -1;
  std::vector<SurveyedPoint> points;
  while (std::getline(in, line)) {
    ++line_no;
    if (IsBlankOrComment(line)) continue;
    const std::vector<std::string> cells = SplitCsvLine(line);
    const std::string where = file_label + ":" + std::to_string(line_no) + ": ";
    double v[5] = {0, 0, 0, 0, 0};
    for (int k = 0; k < columns; ++k) {
      const int c = column[required[k]];
      if (c >= static_cast<int>(cells.size()) || cells[c].empty()) {
        throw Error(where + "column '" + required[k] + "' is empty");
      }
      // Found by fuzzing (tests/fuzz/findings/surveyed_csv): strtod took "1E376" as infinity
      // and stopped at a NUL; a survey holds finite numbers only.
      const std::string cell =
          std::string("column '") + required[k] + "': '" + PrintableText(cells[c]) + "'";
      std::string_view number(cells[c]);
      if (number.size() > 1 && number[0] == '+')
        number.remove_prefix(1);  // "+12.5", as surveyors write
      if (!ParseWhole(number, &v[k])) throw Error(where + cell + " is not a number");
      if (!std::isfinite(v[k])) throw Error(where + cell + " is not finite");
    }
    SurveyedPoint p;
    p.name = name_col >= 0 && name_col < static_cast<int>(cells.size()) && !cells[name_col].empty()
                 ? cells[name_col]
                 : "#" + std::to_string(points.size() + 1);
    p.position_m = Eigen::Vector3d(v[0], v[1], v[2]);
    p.pixel = Eigen::Vector2d(v[3], v[4]);
    points.push_back(p);
  }
  return points;
}

}  // namespace

std::vector<SurveyedPoint> ParseSurveyedPoints(const std::string& csv_text,
                                               const std::string& file_label) {
  return ParsePointTable(csv_text, file_label, true);
}

std::vector<SurveyedPoint> LoadSurveyedPoints(const std::string& path) {
  return ParseSurveyedPoints(ReadTextFile(path, "surveyed points file"), path);
}

std::vector<SurveyedPoint> ParseSurvey(const std::string& csv_text, const std::string& file_label) {
  return ParsePointTable(csv_text, file_label, false);
}

std::vector<SurveyedPoint> LoadSurvey(const std::string& path) {
  return ParseSurvey(ReadTextFile(path, "survey file"), path);
}

void SaveSurveyedPoints(const std::vector<SurveyedPoint>& points, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write the points file");
  out.precision(12);
  out << "name,x_m,y_m,z_m,u_px,v_px\n";
  for (const SurveyedPoint& p : points) {
    out << p.name << ',' << p.position_m.x() << ',' << p.position_m.y() << ',' << p.position_m.z()
        << ',' << p.pixel.x() << ',' << p.pixel.y() << '\n';
  }
  if (!out) throw Error(path + ": write failed (disk full?)");
}

void CheckPointSet(const std::vector<SurveyedPoint>& points, int min_points,
                   const std::string& what) {
  const int n = static_cast<int>(points.size());
  if (n < min_points) {
    throw Error(what + ": " + std::to_string(n) + " points, at least " +
                std::to_string(min_points) + " are needed: survey and click more points");
  }
  for (const SurveyedPoint& p : points) {
    if (!p.position_m.allFinite() || !p.pixel.allFinite()) {
      throw Error(what + ": point '" + p.name + "' has a NaN or infinite coordinate");
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if ((points[i].position_m - points[j].position_m).norm() < 1e-6) {
        throw Error(what + ": points '" + points[i].name + "' and '" + points[j].name +
                    "' have the same 3D position: remove one");
      }
    }
  }
  // Coplanarity from the spread's smallest principal axis against its largest.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const SurveyedPoint& p : points) mean += p.position_m;
  mean /= n;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const SurveyedPoint& p : points)
    scatter += (p.position_m - mean) * (p.position_m - mean).transpose();
  const Eigen::Vector3d sd = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter / n)
                                 .eigenvalues()
                                 .cwiseMax(0.0)
                                 .cwiseSqrt();  // ascending
  if (sd(1) < 1e-6 * std::max(sd(2), 1e-9)) {
    throw Error(what + ": the points lie on one line: add points off it");
  }
  if (sd(0) < 1e-4 * sd(2)) {
    throw Error(what + ": the points lie in one plane: add points off it");
  }
}

}  // namespace lookout
