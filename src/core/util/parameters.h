#pragma once

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace lookout {

// What kind of value a parameter holds; choices are stored by index.
enum class ParameterKind { kDouble, kInt, kBool, kChoice };

// One option of a stage, declared once (GUIDE §2): its dotted key, what it does, its unit and
// its range. Check(), options files, the command line and the options editor all read it.
struct ParameterInfo {
  std::string key;          // "cluster.max_du_px"
  std::string description;  // one line, for tooltips and --help
  std::string unit;         // "px", "m", "s", "" for counts and switches
  ParameterKind kind = ParameterKind::kDouble;
  double min = 0.0, max = 0.0;       // inclusive; for choices 0 .. n-1
  std::vector<std::string> choices;  // kChoice: the names, in index order
};

// The parameters of one options struct O, with typed access to each field.
template <typename O>
class ParameterTable {
 public:
  struct Entry {
    ParameterInfo info;
    std::function<double(const O&)> get;
    std::function<void(O&, double)> set;
  };

  // Each `field` is a captureless accessor, [](O& o) -> T& { return o.some.field; }.
  template <typename F>
  ParameterTable& Double(std::string key, std::string description, std::string unit, double min,
                         double max, F field) {
    return Add(
        {std::move(key),
         std::move(description),
         std::move(unit),
         ParameterKind::kDouble,
         min,
         max,
         {}},
        [field](const O& o) { return field(const_cast<O&>(o)); },
        [field](O& o, double v) { field(o) = v; });
  }
  template <typename F>
  ParameterTable& Int(std::string key, std::string description, std::string unit, int min, int max,
                      F field) {
    return Add(
        {std::move(key),
         std::move(description),
         std::move(unit),
         ParameterKind::kInt,
         static_cast<double>(min),
         static_cast<double>(max),
         {}},
        [field](const O& o) { return static_cast<double>(field(const_cast<O&>(o))); },
        [field](O& o, double v) { field(o) = static_cast<int>(v); });
  }
  template <typename F>
  ParameterTable& Bool(std::string key, std::string description, F field) {
    return Add(
        {std::move(key), std::move(description), "", ParameterKind::kBool, 0.0, 1.0, {}},
        [field](const O& o) { return field(const_cast<O&>(o)) ? 1.0 : 0.0; },
        [field](O& o, double v) { field(o) = v != 0.0; });
  }
  // Choices by name, in the enum's order.
  template <typename F>
  ParameterTable& Choice(std::string key, std::string description, std::vector<std::string> names,
                         F field) {
    using Enum = std::remove_reference_t<decltype(field(std::declval<O&>()))>;
    const double last = static_cast<double>(names.size()) - 1.0;
    return Add(
        {std::move(key), std::move(description), "", ParameterKind::kChoice, 0.0, last,
         std::move(names)},
        [field](const O& o) { return static_cast<double>(field(const_cast<O&>(o))); },
        [field](O& o, double v) { field(o) = static_cast<Enum>(static_cast<int>(v)); });
  }

  // The parameters of a nested options struct, keys prefixed ("cluster." + "max_du_px").
  template <typename Inner, typename F>
  ParameterTable& Nest(const std::string& prefix, const ParameterTable<Inner>& inner, F field) {
    for (const auto& e : inner.entries()) {
      ParameterInfo info = e.info;
      info.key = prefix + info.key;
      auto get = e.get;
      auto set = e.set;
      Add(
          std::move(info), [get, field](const O& o) { return get(field(const_cast<O&>(o))); },
          [set, field](O& o, double v) { set(field(o), v); });
    }
    return *this;
  }

  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* Find(const std::string& key) const {
    for (const Entry& e : entries_) {
      if (e.info.key == key) return &e;
    }
    return nullptr;
  }

 private:
  ParameterTable& Add(ParameterInfo info, std::function<double(const O&)> get,
                      std::function<void(O&, double)> set) {
    entries_.push_back({std::move(info), std::move(get), std::move(set)});
    return *this;
  }
  std::vector<Entry> entries_;
};

// "<key> must be in [min, max] <unit>, got <value>" when value is out of the range (or not
// finite, or not one of the choices); empty when it is fine.
std::string ParameterRangeError(const ParameterInfo& info, double value);
// A value as text: numbers as numbers, switches as true/false, choices by name.
std::string FormatParameter(const ParameterInfo& info, double value);
// Parses text for a parameter (the inverse of FormatParameter); throws lookout::Error naming
// the key when it is not a valid value.
double ParseParameter(const ParameterInfo& info, const std::string& text);

// Throws lookout::Error with the first out-of-range field; `prefix` is put before its key.
template <typename O>
void CheckParameters(const ParameterTable<O>& table, const O& options,
                     const std::string& prefix = "");

// A YAML options map flattened to dotted keys with their scalar text and line, for files.
struct ParameterText {
  std::string key;
  std::string value;
  int line = 0;
};
// Throws lookout::Error naming `label` and the line for a syntax error or a non-scalar leaf.
std::vector<ParameterText> FlattenYamlParameters(const std::string& yaml_text,
                                                 const std::string& label);
// Nested YAML of dotted keys and values, in the given order.
std::string NestYamlParameters(const std::vector<std::pair<std::string, std::string>>& values);

// Options from YAML text: every key optional (defaults stay), unknown keys and bad values
// rejected with a message "label:line: key: ...". With a `section`, only the keys under that
// top-level map are read ("tracking" reads tracking.confirm_hits as confirm_hits); without
// one, the keys under the `other_sections` maps are left to their own tables.
template <typename O>
O ParseParameters(const ParameterTable<O>& table, const std::string& yaml_text,
                  const std::string& label, O options = O{}, const std::string& section = "",
                  const std::vector<std::string>& other_sections = {});
// All parameters as YAML, loadable by ParseParameters.
template <typename O>
std::string FormatParameters(const ParameterTable<O>& table, const O& options);

}  // namespace lookout

#include "core/util/parameters_impl.h"
