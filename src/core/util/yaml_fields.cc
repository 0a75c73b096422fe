#include "core/util/yaml_fields.h"

#include "core/util/check.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lookout {

YamlFields::YamlFields(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) Fail("", "must be a map of key: value");
}

std::string YamlFields::KeyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void YamlFields::Fail(const std::string& key, const std::string& what) const {
  const std::string where = KeyPath(key);
  throw Error(file_ + ": " + (where.empty() ? "" : where + ": ") + what);
}

void YamlFields::RejectUnknown(std::initializer_list<const char*> known) const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& item : node_) {
    // Found by fuzzing (tests/fuzz): a YAML complex key ("? a: b") is not text.
    if (!item.first.IsScalar())
      Fail("", "a key that is not text (line " + std::to_string(item.first.Mark().line + 1) + ")");
    const std::string key = item.first.as<std::string>();
    bool found = false;
    std::string list;
    for (const char* k : known) {
      found = found || key == k;
      list += std::string(list.empty() ? "" : ", ") + k;
    }
    if (!found) Fail(key, "unknown key (known here: " + list + ")");
  }
}

bool YamlFields::Has(const char* key) const { return node_ && node_.IsMap() && node_[key]; }

double YamlFields::Double(const char* key) const {
  if (!Has(key)) Fail(key, "missing (a number is required)");
  double value = 0.0;
  try {
    value = node_[key].as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "must be a number, got '" + node_[key].as<std::string>("?") + "'");
  }
  if (!std::isfinite(value)) Fail(key, "must be a finite number");
  return value;
}

double YamlFields::Double(const char* key, double fallback) const {
  return Has(key) ? Double(key) : fallback;
}

double YamlFields::DoubleIn(const char* key, double fallback, double min, double max) const {
  const double value = Double(key, fallback);
  if (value < min || value > max) {
    std::ostringstream out;
    out << "must be in [" << min << ", " << max << "], got " << value;
    Fail(key, out.str());
  }
  return value;
}

int YamlFields::Int(const char* key, int fallback, int min, int max) const {
  const double value = DoubleIn(key, fallback, min, max);
  if (value != std::floor(value)) Fail(key, "must be a whole number");
  return static_cast<int>(value);
}

std::string YamlFields::String(const char* key) const {
  if (!Has(key)) Fail(key, "missing (text is required)");
  if (!node_[key].IsScalar()) Fail(key, "must be text");
  return node_[key].as<std::string>();
}

std::string YamlFields::String(const char* key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}

std::vector<double> YamlFields::Doubles(const char* key, size_t count) const {
  if (!Has(key)) Fail(key, "missing (a list of " + std::to_string(count) + " numbers)");
  const YAML::Node list = node_[key];
  if (!list.IsSequence() || list.size() != count) {
    Fail(key, "must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (const auto& item : list) {
    try {
      values.push_back(item.as<double>());
    } catch (const YAML::Exception&) {
      Fail(key, "must hold numbers only");
    }
    if (!std::isfinite(values.back())) Fail(key, "must hold finite numbers");
  }
  return values;
}

YamlFields YamlFields::Map(const char* key) const {
  if (!Has(key)) Fail(key, "missing (a map is required)");
  return YamlFields(node_[key], file_, KeyPath(key));
}

YamlFields YamlFields::MapOrEmpty(const char* key) const {
  return Has(key) ? Map(key) : YamlFields(YAML::Node(YAML::NodeType::Map), file_, KeyPath(key));
}

std::vector<YamlFields> YamlFields::List(const char* key) const {
  std::vector<YamlFields> items;
  if (!Has(key)) return items;
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) Fail(key, "must be a list");
  for (size_t i = 0; i < list.size(); ++i) {
    items.emplace_back(list[i], file_, KeyPath(key) + "[" + std::to_string(i) + "]");
  }
  return items;
}

std::string ReadTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": " + what + " not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node ParseYamlText(const std::string& text, const std::string& file_label) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(file_label + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                ": " + e.msg);
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": file not found");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw Error(path + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " +
                e.msg);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": cannot be read: " + e.what());
  }
}

}  // namespace lookout
