#include "core/io/truth_file.h"

#include "core/util/check.h"
#include "core/util/units.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>

#include <nlohmann/json.hpp>

namespace lookout {
namespace {

using nlohmann::json;

constexpr const char* kViewStateNames[] = {"visible", "partly_hull_down", "hull_down", "hidden",
                                           "out_of_view"};

// Strict reading of one JSON object of a truth line: every error names the file, the line and
// the dotted field path ("truth.jsonl: line 3: targets[1].views.left.state: missing").
class JsonFields {
 public:
  JsonFields(const json& node, const std::string& where, std::string path)
      : node_(node), where_(where), path_(std::move(path)) {
    if (!node_.is_object()) Fail("", "must be an object");
  }

  double Number(const char* key) const {
    const json& value = At(key);
    if (!value.is_number()) Fail(key, "must be a number, got " + value.dump());
    return value.get<double>();
  }
  std::string Text(const char* key) const {
    const json& value = At(key);
    if (!value.is_string()) Fail(key, "must be text, got " + value.dump());
    return value.get<std::string>();
  }
  JsonFields Object(const char* key) const { return JsonFields(At(key), where_, Path(key)); }
  bool Has(const char* key) const { return node_.contains(key); }

  // A list of `count` numbers (count 0: any length).
  std::vector<double> Numbers(const char* key, size_t count) const {
    const json& value = At(key);
    if (!value.is_array() || (count > 0 && value.size() != count)) {
      Fail(key, "must be a list of " + std::to_string(count) + " numbers, got " + value.dump());
    }
    std::vector<double> numbers;
    for (const json& item : value) {
      if (!item.is_number()) Fail(key, "must hold numbers only, got " + value.dump());
      numbers.push_back(item.get<double>());
    }
    return numbers;
  }
  std::vector<JsonFields> Objects(const char* key) const {
    const json& value = At(key);
    if (!value.is_array()) Fail(key, "must be a list");
    std::vector<JsonFields> objects;
    for (size_t i = 0; i < value.size(); ++i) {
      objects.emplace_back(value[i], where_, Path(key) + "[" + std::to_string(i) + "]");
    }
    return objects;
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw Error(where_ + ": " + Path(key) + (Path(key).empty() ? "" : ": ") + what);
  }

 private:
  std::string Path(const std::string& key) const {
    if (path_.empty() || key.empty()) return path_ + key;
    return path_ + "." + key;
  }
  const json& At(const char* key) const {
    if (!node_.contains(key)) Fail(key, "missing");
    return node_.at(key);
  }

  const json& node_;
  const std::string& where_;
  std::string path_;
};

// Calls `parse` with each non-empty line of a truth file as a JSON object.
void ForEachTruthLine(const std::string& truth_path,
                      const std::function<void(const JsonFields&)>& parse) {
  std::ifstream in(truth_path);
  if (!in) throw Error(truth_path + ": ground truth file not found or not readable");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = truth_path + ": line " + std::to_string(number);
    json frame;
    try {
      frame = json::parse(line);
    } catch (const json::exception& e) {
      throw Error(where + ": not valid JSON (" + e.what() + ")");
    }
    parse(JsonFields(frame, where, ""));
  }
}

TruthView ParseView(const JsonFields& view) {
  TruthView out;
  const std::string state = view.Text("state");
  const auto* found = std::find(std::begin(kViewStateNames), std::end(kViewStateNames), state);
  if (found == std::end(kViewStateNames)) view.Fail("state", "unknown view state '" + state + "'");
  out.state = static_cast<TruthViewState>(found - std::begin(kViewStateNames));
  if (view.Has("box_px")) {
    const std::vector<double> box = view.Numbers("box_px", 4);
    out.box_px = std::array<double, 4>{box[0], box[1], box[2], box[3]};
  }
  return out;
}

TruthTarget ParseTarget(const JsonFields& target) {
  TruthTarget out;
  out.name = target.Text("name");
  out.type = target.Text("type");
  out.length_m = target.Number("length_m");
  const std::vector<double> p = target.Numbers("position_m", 3);
  out.position_m = Eigen::Vector3d(p[0], p[1], p[2]);
  out.range_m = target.Number("range_m");
  out.bearing_deg = target.Number("bearing_deg");
  out.course_deg = target.Number("course_deg");
  out.speed_kn = target.Number("speed_kn");
  if (target.Has("mmsi")) out.mmsi = static_cast<uint32_t>(target.Number("mmsi"));
  const JsonFields views = target.Object("views");
  out.left = ParseView(views.Object("left"));
  out.right = ParseView(views.Object("right"));
  return out;
}

}  // namespace

const char* TruthViewStateName(TruthViewState state) {
  return kViewStateNames[static_cast<int>(state)];
}

std::vector<Attitude> ReadTruthAttitudes(const std::string& truth_path) {
  std::vector<Attitude> attitudes;
  ForEachTruthLine(truth_path, [&attitudes](const JsonFields& frame) {
    const JsonFields left = frame.Object("cameras").Object("left");
    attitudes.push_back({left.Number("roll_deg"), left.Number("pitch_deg")});
  });
  return attitudes;
}

Eigen::Vector2d TruthFrame::OwnVelocityMps() const {
  const double speed_mps = own_speed_kn * kKnotMps;
  if (!own_heading_deg || !own_cog_deg) return {0.0, speed_mps};
  const double relative_rad = DegToRad(*own_cog_deg - *own_heading_deg);
  return speed_mps * Eigen::Vector2d(std::sin(relative_rad), std::cos(relative_rad));
}

std::vector<TruthFrame> ReadTruthFrames(const std::string& truth_path) {
  std::vector<TruthFrame> frames;
  ForEachTruthLine(truth_path, [&frames](const JsonFields& line) {
    TruthFrame frame;
    frame.frame = static_cast<int64_t>(line.Number("frame"));
    frame.time_s = line.Number("time_s");
    const JsonFields own = line.Object("own_ship");
    frame.own_speed_kn = own.Number("speed_kn");
    if (own.Has("heading_deg")) frame.own_heading_deg = own.Number("heading_deg");
    if (own.Has("cog_deg")) frame.own_cog_deg = own.Number("cog_deg");
    if (own.Has("rot_deg_per_min")) frame.own_rot_deg_per_min = own.Number("rot_deg_per_min");
    if (own.Has("lat_deg")) frame.own_lat_deg = own.Number("lat_deg");
    if (own.Has("lon_deg")) frame.own_lon_deg = own.Number("lon_deg");
    for (const JsonFields& target : line.Objects("targets")) {
      frame.targets.push_back(ParseTarget(target));
    }
    frames.push_back(std::move(frame));
  });
  return frames;
}

}  // namespace lookout
