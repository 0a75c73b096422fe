#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace lookout {

// One row of a tracks file (`lookout process`): a target in one frame. World frame: Z ahead,
// X to starboard; course and bearing clockwise from own heading; speed over ground.
// Unknown values (course while acquiring) are NaN in memory and empty fields in the file.
struct TrackRow {
  int64_t frame = 0;
  double time_s = 0.0;
  int id = 0;
  std::string state;  // acquiring, tracking, lost
  double range_m = 0.0;
  double bearing_deg = 0.0;
  double x_m = 0.0;
  double z_m = 0.0;
  double course_deg = 0.0;
  double speed_kn = 0.0;
  double cpa_m = 0.0;
  double tcpa_s = 0.0;
  double length_m = 0.0;
  double confidence = 0.0;
  // Who it is (AIS fusion, issue 18): "camera" or "fused"; a fused target's MMSI and AIS name.
  std::string source = "camera";
  uint32_t mmsi = 0;  // 0: none (an empty field)
  std::string name;   // commas become spaces
  // The tracker's verdict (Target::vector_valid): course, speed, CPA and TCPA shown as valid;
  // empty in files written before the column.
  std::optional<bool> vector_valid;
};

// The header line: frame,time_s,id,state,range_m,bearing_deg,x_m,z_m,course_deg,speed_kn,
// cpa_m,tcpa_s,length_m,confidence,source,mmsi,name,vector (valid or provisional)
void WriteTrackCsvHeader(std::ostream& out);
void WriteTrackCsvRow(std::ostream& out, const TrackRow& row);

// Reads a tracks file, also one written before the identity columns (source "camera") or the
// vector column (vector_valid empty).
// Throws lookout::Error naming the file, line and column of a bad field.
std::vector<TrackRow> ReadTrackCsv(const std::string& path);

}  // namespace lookout
