#include "core/pipeline/options_io.h"

#include "core/util/check.h"
#include "core/util/parameters.h"
#include "core/util/parameters_impl.h"
#include "core/util/yaml_fields.h"

namespace lookout {

MeasurementOptions ParseMeasurementOptions(const std::string& yaml_text, const std::string& label) {
  // The measurement's keys sit at the top level, beside the tracking: and motion: sections.
  MeasurementOptions o =
      ParseParameters(MeasurementParameters(), yaml_text, label, MeasurementOptions{}, "",
                      {"tracking", "motion", "alerts", "fusion"});
  // What one field alone cannot tell (odd windows, band order) lives in the stages' Check().
  try {
    o.Check();
  } catch (const Error& e) {
    throw Error(label + ": " + e.what());
  }
  return o;
}

MeasurementOptions LoadMeasurementOptions(const std::string& path) {
  return ParseMeasurementOptions(ReadTextFile(path, "options file"), path);
}

PipelineOptions ParsePipelineOptions(const std::string& yaml_text, const std::string& label) {
  PipelineOptions o;
  o.measurement = ParseMeasurementOptions(yaml_text, label);
  o.tracking = ParseParameters(TrackerParameters(), yaml_text, label, TrackerOptions{}, "tracking");
  o.motion = ParseParameters(MotionParameters(), yaml_text, label, MotionOptions{}, "motion");
  o.alerts = ParseParameters(AlertParameters(), yaml_text, label, AlertOptions{}, "alerts");
  o.fusion = ParseParameters(FusionParameters(), yaml_text, label, FusionOptions{}, "fusion");
  try {
    o.alerts.Check();  // the guard zone's band order
  } catch (const Error& e) {
    throw Error(label + ": " + e.what());
  }
  return o;
}

PipelineOptions LoadPipelineOptions(const std::string& path) {
  return ParsePipelineOptions(ReadTextFile(path, "options file"), path);
}

namespace {

template <typename O>
void AppendValues(const ParameterTable<O>& table, const O& options, const std::string& section,
                  std::vector<std::pair<std::string, std::string>>* values) {
  for (const auto& e : table.entries()) {
    values->emplace_back(section + e.info.key, FormatParameter(e.info, e.get(options)));
  }
}

}  // namespace

std::string FormatPipelineOptions(const PipelineOptions& o) {
  std::vector<std::pair<std::string, std::string>> values;
  AppendValues(MeasurementParameters(), o.measurement, "", &values);
  AppendValues(TrackerParameters(), o.tracking, "tracking.", &values);
  AppendValues(MotionParameters(), o.motion, "motion.", &values);
  AppendValues(AlertParameters(), o.alerts, "alerts.", &values);
  AppendValues(FusionParameters(), o.fusion, "fusion.", &values);
  return NestYamlParameters(values);
}

}  // namespace lookout
