#include "core/util/parameters.h"

#include "core/util/check.h"
#include "core/util/yaml_fields.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace lookout {
namespace {

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string ParameterRangeError(const ParameterInfo& info, double value) {
  const bool ok = std::isfinite(value) && value >= info.min && value <= info.max;
  if (ok) return "";
  std::string range;
  switch (info.kind) {
    case ParameterKind::kBool:
      range = "true or false";
      break;
    case ParameterKind::kChoice: {
      range = "one of";
      for (const std::string& c : info.choices) range += " " + c;
      break;
    }
    default:
      range = "[" + Number(info.min) + ", " + Number(info.max) + "]" +
              (info.unit.empty() ? "" : " " + info.unit);
  }
  return info.key + " must be " +
         (info.kind == ParameterKind::kChoice || info.kind == ParameterKind::kBool ? "" : "in ") +
         range + ", got " + Number(value);
}

std::string FormatParameter(const ParameterInfo& info, double value) {
  switch (info.kind) {
    case ParameterKind::kBool:
      return value != 0.0 ? "true" : "false";
    case ParameterKind::kChoice: {
      const int i = static_cast<int>(value);
      return i >= 0 && i < static_cast<int>(info.choices.size()) ? info.choices[i] : Number(value);
    }
    default:
      return Number(value);
  }
}

double ParseParameter(const ParameterInfo& info, const std::string& text) {
  double value = 0.0;
  bool parsed = false;
  switch (info.kind) {
    case ParameterKind::kBool:
      parsed = text == "true" || text == "false";
      value = text == "true" ? 1.0 : 0.0;
      break;
    case ParameterKind::kChoice:
      for (size_t i = 0; i < info.choices.size(); ++i) {
        if (info.choices[i] == text) {
          value = static_cast<double>(i);
          parsed = true;
        }
      }
      break;
    default: {
      char* end = nullptr;
      value = std::strtod(text.c_str(), &end);
      parsed = !text.empty() && end == text.c_str() + text.size() &&
               (info.kind != ParameterKind::kInt || value == std::floor(value));
    }
  }
  if (!parsed) {
    const char* expected = info.kind == ParameterKind::kInt      ? "an integer"
                           : info.kind == ParameterKind::kDouble ? "a number"
                                                                 : "a valid value";
    throw Error(info.key + ": expected " + expected + ", got '" + text + "'");
  }
  const std::string error = ParameterRangeError(info, value);
  if (!error.empty()) throw Error(error);
  return value;
}

namespace {

void Flatten(const YAML::Node& node, const std::string& prefix, const std::string& label,
             std::vector<ParameterText>* out) {
  for (const auto& item : node) {
    if (!item.first.IsScalar()) {
      // Found by fuzzing (tests/fuzz): a YAML complex key ("? a: b") is not text.
      throw Error(label + ":" + std::to_string(item.first.Mark().line + 1) + ": " + prefix +
                  "(a key that is not text)");
    }
    const std::string key = prefix + item.first.as<std::string>();
    const YAML::Node& value = item.second;
    const int line = value.Mark().line + 1;
    if (value.IsMap()) {
      Flatten(value, key + ".", label, out);
    } else if (value.IsScalar()) {
      out->push_back({key, value.as<std::string>(), line});
    } else {
      throw Error(label + ":" + std::to_string(line) + ": " + key + ": expected a value or a map");
    }
  }
}

}  // namespace

std::vector<ParameterText> FlattenYamlParameters(const std::string& yaml_text,
                                                 const std::string& label) {
  const YAML::Node root = ParseYamlText(yaml_text, label);
  std::vector<ParameterText> out;
  if (root.IsNull()) return out;
  if (!root.IsMap()) throw Error(label + ": expected a map of options");
  Flatten(root, "", label, &out);
  return out;
}

std::string NestYamlParameters(const std::vector<std::pair<std::string, std::string>>& values) {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& [key, value] : values) {
    YAML::Node node = root;
    size_t start = 0;
    for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
      node.reset(node[key.substr(start, dot - start)]);
      start = dot + 1;
    }
    node[key.substr(start)] = value;
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace lookout
