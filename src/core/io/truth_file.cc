#include "core/io/truth_file.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "core/util/check.h"

namespace lookout {

std::vector<Attitude> ReadTruthAttitudes(const std::string& truth_path) {
  std::ifstream in(truth_path);
  if (!in) throw Error(truth_path + ": ground truth file not found or not readable");
  std::vector<Attitude> attitudes;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    try {
      const nlohmann::json frame = nlohmann::json::parse(line);
      const nlohmann::json& left = frame.at("cameras").at("left");
      attitudes.push_back({left.at("roll_deg").get<double>(), left.at("pitch_deg").get<double>()});
    } catch (const nlohmann::json::exception& e) {
      throw Error(truth_path + ": line " + std::to_string(number) + ": " + e.what());
    }
  }
  return attitudes;
}

}  // namespace lookout
