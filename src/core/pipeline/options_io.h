#pragma once

#include "core/pipeline/measurement.h"
#include "core/pipeline/pipeline.h"

#include <string>

namespace lookout {

// Measurement options from YAML (docs/ARCHITECTURE.md, "Options files"): every key optional,
// unknown keys and bad values rejected with a message naming the file and key.
MeasurementOptions LoadMeasurementOptions(const std::string& path);
MeasurementOptions ParseMeasurementOptions(const std::string& yaml_text, const std::string& label);

// Pipeline options: the measurement keys at the top level, the tracker's under `tracking:`
// (TrackerParameters()), own-ship motion's under `motion:` (MotionParameters()).
PipelineOptions LoadPipelineOptions(const std::string& path);
PipelineOptions ParsePipelineOptions(const std::string& yaml_text, const std::string& label);
// Every key of the options, as a file ParsePipelineOptions reads back to the same options.
std::string FormatPipelineOptions(const PipelineOptions& options);

}  // namespace lookout
