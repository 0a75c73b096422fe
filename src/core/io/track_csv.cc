#include "core/io/track_csv.h"

#include "core/util/check.h"
#include "core/util/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string_view>

namespace lookout {
namespace {

// The columns after `state`: all optional numbers (NaN <-> empty field), with the decimals
// that keep centimetres, milliseconds and hundredths of a degree.
struct NumberColumn {
  const char* name;
  double TrackRow::*field;
  int decimals;
};
constexpr NumberColumn kNumberColumns[] = {
    {"range_m", &TrackRow::range_m, 2},
    {"bearing_deg", &TrackRow::bearing_deg, 3},
    {"x_m", &TrackRow::x_m, 2},
    {"z_m", &TrackRow::z_m, 2},
    {"course_deg", &TrackRow::course_deg, 2},
    {"speed_kn", &TrackRow::speed_kn, 3},
    {"cpa_m", &TrackRow::cpa_m, 2},
    {"tcpa_s", &TrackRow::tcpa_s, 2},
    {"length_m", &TrackRow::length_m, 2},
    {"confidence", &TrackRow::confidence, 3},
};
constexpr const char* kLeadingColumns[] = {"frame", "time_s", "id", "state"};
constexpr size_t kLeading = std::size(kLeadingColumns);
// After the numbers, who the target is (AIS fusion); files written before them lack these.
constexpr const char* kIdentityColumns[] = {"source", "mmsi", "name"};
constexpr size_t kNumbersEnd = kLeading + std::size(kNumberColumns);
constexpr size_t kIdentityEnd = kNumbersEnd + std::size(kIdentityColumns);
// Last, the tracker's verdict on the vector; files written before it lack the column.
constexpr const char* kVectorColumn = "vector";
constexpr size_t kColumnCount = kIdentityEnd + 1;

// The columns of the three generations of the file: numbers only, with identity, with vector.
enum class Layout { kNumbers, kIdentity, kFull };

size_t ColumnsOf(Layout layout) {
  return layout == Layout::kNumbers    ? kNumbersEnd
         : layout == Layout::kIdentity ? kIdentityEnd
                                       : kColumnCount;
}

std::string Header(Layout layout = Layout::kFull) {
  std::string header;
  for (const char* name : kLeadingColumns) header += std::string(header.empty() ? "" : ",") + name;
  for (const NumberColumn& c : kNumberColumns) header += std::string(",") + c.name;
  if (layout != Layout::kNumbers) {
    for (const char* name : kIdentityColumns) header += std::string(",") + name;
  }
  if (layout == Layout::kFull) header += std::string(",") + kVectorColumn;
  return header;
}

const char* ColumnName(size_t column) {
  if (column < kLeading) return kLeadingColumns[column];
  if (column < kNumbersEnd) return kNumberColumns[column - kLeading].name;
  if (column < kIdentityEnd) return kIdentityColumns[column - kNumbersEnd];
  return kVectorColumn;
}

bool IsTrackState(std::string_view state) {
  return state == "acquiring" || state == "tracking" || state == "lost";
}

// Reads one line of a tracks file; every error names the file, line and column.
class RowParser {
 public:
  RowParser(const std::string& path, int line, Layout layout)
      : path_(path), line_(line), layout_(layout) {}

  TrackRow Parse(std::string_view text) const {
    std::vector<std::string_view> fields;
    for (size_t start = 0;;) {
      const size_t comma = text.find(',', start);
      fields.push_back(text.substr(start, comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    const size_t expected = ColumnsOf(layout_);
    if (fields.size() != expected) {
      throw Error(Where() + ": " + std::to_string(fields.size()) + " fields, expected " +
                  std::to_string(expected) + " (" + Header(layout_) + ")");
    }
    TrackRow row;
    row.frame = Whole<int64_t>(fields, 0);
    row.time_s = Number(fields, 1, false);
    row.id = Whole<int>(fields, 2);
    row.state = std::string(fields[3]);
    if (!IsTrackState(row.state)) Fail(3, fields[3], "is not acquiring, tracking or lost");
    for (size_t i = 0; i < std::size(kNumberColumns); ++i) {
      row.*kNumberColumns[i].field = Number(fields, kLeading + i, true);
    }
    if (layout_ == Layout::kNumbers) return row;
    row.source = fields[kNumbersEnd].empty() ? "camera" : std::string(fields[kNumbersEnd]);
    if (row.source != "camera" && row.source != "fused")
      Fail(kNumbersEnd, fields[kNumbersEnd], "is not camera or fused");
    if (!fields[kNumbersEnd + 1].empty()) row.mmsi = Whole<uint32_t>(fields, kNumbersEnd + 1);
    row.name = std::string(fields[kNumbersEnd + 2]);
    if (layout_ == Layout::kIdentity) return row;
    const std::string_view vector = fields[kIdentityEnd];
    if (vector != "valid" && vector != "provisional")
      Fail(kIdentityEnd, vector, "is not valid or provisional");
    row.vector_valid = vector == "valid";
    return row;
  }

 private:
  std::string Where() const { return path_ + ": line " + std::to_string(line_); }

  [[noreturn]] void Fail(size_t column, std::string_view field, const char* what) const {
    throw Error(Where() + ", column " + std::to_string(column + 1) + " (" + ColumnName(column) +
                "): '" + std::string(field) + "' " + what);
  }

  template <typename T>
  T Whole(const std::vector<std::string_view>& fields, size_t column) const {
    T value{};
    if (!ParseWhole(fields[column], &value)) Fail(column, fields[column], "is not a whole number");
    return value;
  }

  double Number(const std::vector<std::string_view>& fields, size_t column, bool optional) const {
    if (fields[column].empty() && optional) return std::nan("");
    double value = 0.0;
    if (!ParseWhole(fields[column], &value)) Fail(column, fields[column], "is not a number");
    return value;
  }

  const std::string& path_;
  int line_;
  Layout layout_;
};

}  // namespace

void WriteTrackCsvHeader(std::ostream& out) { out << Header() << '\n'; }

void WriteTrackCsvRow(std::ostream& out, const TrackRow& row) {
  LOOKOUT_CHECK(IsTrackState(row.state)) << "track state '" << row.state << "' is not known";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%lld,%.4f,%d,", static_cast<long long>(row.frame),
                row.time_s, row.id);
  out << buffer << row.state;
  for (const NumberColumn& c : kNumberColumns) {
    out << ',';
    const double value = row.*c.field;
    if (std::isnan(value)) continue;  // unknown: an empty field
    std::snprintf(buffer, sizeof(buffer), "%.*f", c.decimals, value);
    out << buffer;
  }
  std::string name = row.name;
  std::replace(name.begin(), name.end(), ',', ' ');  // 6-bit ASCII has commas; CSV does not
  out << ',' << (row.source.empty() ? "camera" : row.source) << ',';
  if (row.mmsi != 0) out << row.mmsi;
  out << ',' << name << ',' << (row.vector_valid.value_or(false) ? "valid" : "provisional") << '\n';
}

std::vector<TrackRow> ReadTrackCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": tracks file not found or not readable");
  std::string line;
  std::optional<Layout> layout;
  if (std::getline(in, line)) {
    for (const Layout l : {Layout::kFull, Layout::kIdentity, Layout::kNumbers}) {
      if (StripCarriageReturn(line) == Header(l)) layout = l;
    }
  }
  if (!layout) {
    throw Error(path + ": line 1: expected the tracks header '" + Header() +
                "' (a file written by lookout process)");
  }
  std::vector<TrackRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::string_view text = StripCarriageReturn(line);
    if (text.empty()) continue;
    rows.push_back(RowParser(path, number, *layout).Parse(text));
  }
  return rows;
}

}  // namespace lookout
