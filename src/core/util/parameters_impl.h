#pragma once

#include "core/util/check.h"

namespace lookout {

template <typename O>
void CheckParameters(const ParameterTable<O>& table, const O& options, const std::string& prefix) {
  for (const auto& e : table.entries()) {
    const std::string error = ParameterRangeError(e.info, e.get(options));
    if (!error.empty()) throw Error(prefix + error);
  }
}

template <typename O>
O ParseParameters(const ParameterTable<O>& table, const std::string& yaml_text,
                  const std::string& label, O options, const std::string& section,
                  const std::vector<std::string>& other_sections) {
  const std::string prefix = section.empty() ? "" : section + ".";
  const auto in_other_section = [&other_sections](const std::string& key) {
    for (const std::string& other : other_sections) {
      if (key.compare(0, other.size() + 1, other + ".") == 0) return true;
    }
    return false;
  };
  for (const ParameterText& p : FlattenYamlParameters(yaml_text, label)) {
    if (p.key.compare(0, prefix.size(), prefix) != 0 || in_other_section(p.key)) continue;
    const std::string key = p.key.substr(prefix.size());
    const std::string where = label + ":" + std::to_string(p.line) + ": " + prefix;
    const auto* entry = table.Find(key);
    if (entry == nullptr) throw Error(where + key + ": unknown key");
    try {
      entry->set(options, ParseParameter(entry->info, p.value));
    } catch (const Error& e) {
      throw Error(where + e.what());
    }
  }
  return options;
}

template <typename O>
std::string FormatParameters(const ParameterTable<O>& table, const O& options) {
  std::vector<std::pair<std::string, std::string>> values;
  for (const auto& e : table.entries())
    values.emplace_back(e.info.key, FormatParameter(e.info, e.get(options)));
  return NestYamlParameters(values);
}

}  // namespace lookout
