#include "core/io/track_csv.h"

#include "core/util/check.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace lookout {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Files written before AIS fusion have no identity columns; they still read.
constexpr const char* kHeader =
    "frame,time_s,id,state,range_m,bearing_deg,x_m,z_m,course_deg,speed_kn,cpa_m,tcpa_s,"
    "length_m,confidence";
constexpr const char* kHeaderWithIdentity =
    "frame,time_s,id,state,range_m,bearing_deg,x_m,z_m,course_deg,speed_kn,cpa_m,tcpa_s,"
    "length_m,confidence,source,mmsi,name";
constexpr const char* kHeaderWithVector =
    "frame,time_s,id,state,range_m,bearing_deg,x_m,z_m,course_deg,speed_kn,cpa_m,tcpa_s,"
    "length_m,confidence,source,mmsi,name,vector";

fs::path TempFile(const std::string& name) {
  return fs::temp_directory_path() / ("lookout_track_csv_" + std::to_string(getpid()) + "_" + name);
}

std::string ErrorOf(const std::string& text) {
  const fs::path path = TempFile("bad.csv");
  std::ofstream(path) << text;
  std::string message;
  try {
    ReadTrackCsv(path.string());
  } catch (const Error& e) {
    message = e.what();
  }
  fs::remove(path);
  return message;
}

TrackRow ExampleRow() {
  TrackRow row;
  row.frame = 42;
  row.time_s = 4.2;
  row.id = 7;
  row.state = "tracking";
  row.range_m = 1523.25;
  row.bearing_deg = 12.125;
  row.x_m = 316.5;
  row.z_m = -1489.75;
  row.course_deg = 271.5;
  row.speed_kn = 14.25;
  row.cpa_m = 402.5;
  row.tcpa_s = -30.5;
  row.length_m = 118.0;
  row.confidence = 0.875;
  return row;
}

TEST(TrackCsv, HeaderIsTheDocumentedOne) {
  std::ostringstream out;
  WriteTrackCsvHeader(out);
  EXPECT_EQ(out.str(), std::string(kHeaderWithVector) + "\n");
}

TEST(TrackCsv, VectorVerdictRoundTripsAndOlderFilesHaveNone) {
  TrackRow valid = ExampleRow();
  valid.vector_valid = true;
  TrackRow provisional = ExampleRow();
  provisional.vector_valid = false;
  const fs::path path = TempFile("vector.csv");
  {
    std::ofstream out(path);
    WriteTrackCsvHeader(out);
    WriteTrackCsvRow(out, valid);
    WriteTrackCsvRow(out, provisional);
  }
  const std::vector<TrackRow> rows = ReadTrackCsv(path.string());
  fs::remove(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].vector_valid, std::optional<bool>(true));
  EXPECT_EQ(rows[1].vector_valid, std::optional<bool>(false));
  // A file of the identity generation reads without a verdict.
  const fs::path older = TempFile("older.csv");
  std::ofstream(older) << kHeaderWithIdentity << "\n0,0.0,3,lost,1,2,3,4,,6,7,8,9,1,camera,,\n";
  const std::vector<TrackRow> old_rows = ReadTrackCsv(older.string());
  fs::remove(older);
  ASSERT_EQ(old_rows.size(), 1u);
  EXPECT_FALSE(old_rows[0].vector_valid.has_value());
  EXPECT_THAT(ErrorOf(std::string(kHeaderWithVector) +
                      "\n0,0.0,1,lost,1,2,3,4,5,6,7,8,9,1,camera,,,maybe\n"),
              HasSubstr("column 18 (vector): 'maybe' is not valid or provisional"));
}

TEST(TrackCsv, IdentityRoundTrips) {
  TrackRow fused = ExampleRow();
  fused.source = "fused";
  fused.mmsi = 211876540;
  fused.name = "BALTIC STAR, KIEL";
  const TrackRow camera = ExampleRow();
  const fs::path path = TempFile("identity.csv");
  {
    std::ofstream out(path);
    WriteTrackCsvHeader(out);
    WriteTrackCsvRow(out, fused);
    WriteTrackCsvRow(out, camera);
  }
  const std::vector<TrackRow> rows = ReadTrackCsv(path.string());
  fs::remove(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].source, "fused");
  EXPECT_EQ(rows[0].mmsi, 211876540u);
  EXPECT_EQ(rows[0].name, "BALTIC STAR  KIEL");  // the comma would split the row
  EXPECT_EQ(rows[1].source, "camera");
  EXPECT_EQ(rows[1].mmsi, 0u);
  EXPECT_EQ(rows[1].name, "");
  EXPECT_THAT(ErrorOf(std::string(kHeaderWithVector) +
                      "\n0,0.0,1,lost,1,2,3,4,5,6,7,8,9,1,radar,,,valid\n"),
              HasSubstr("column 15 (source): 'radar' is not camera or fused"));
}

TEST(TrackCsv, RoundTripKeepsValuesAndNan) {
  TrackRow acquiring = ExampleRow();
  acquiring.frame = 43;
  acquiring.id = 12;
  acquiring.state = "acquiring";
  acquiring.course_deg = acquiring.speed_kn = acquiring.cpa_m = acquiring.tcpa_s = std::nan("");
  const fs::path path = TempFile("round_trip.csv");
  {
    std::ofstream out(path);
    WriteTrackCsvHeader(out);
    WriteTrackCsvRow(out, ExampleRow());
    WriteTrackCsvRow(out, acquiring);
  }
  const std::vector<TrackRow> rows = ReadTrackCsv(path.string());
  fs::remove(path);
  ASSERT_EQ(rows.size(), 2u);
  const TrackRow expected = ExampleRow();
  EXPECT_EQ(rows[0].frame, 42);
  EXPECT_DOUBLE_EQ(rows[0].time_s, 4.2);
  EXPECT_EQ(rows[0].id, 7);
  EXPECT_EQ(rows[0].state, "tracking");
  // The values are exact in the written decimals.
  EXPECT_DOUBLE_EQ(rows[0].range_m, expected.range_m);
  EXPECT_DOUBLE_EQ(rows[0].bearing_deg, expected.bearing_deg);
  EXPECT_DOUBLE_EQ(rows[0].x_m, expected.x_m);
  EXPECT_DOUBLE_EQ(rows[0].z_m, expected.z_m);
  EXPECT_DOUBLE_EQ(rows[0].course_deg, expected.course_deg);
  EXPECT_DOUBLE_EQ(rows[0].speed_kn, expected.speed_kn);
  EXPECT_DOUBLE_EQ(rows[0].cpa_m, expected.cpa_m);
  EXPECT_DOUBLE_EQ(rows[0].tcpa_s, expected.tcpa_s);
  EXPECT_DOUBLE_EQ(rows[0].length_m, expected.length_m);
  EXPECT_DOUBLE_EQ(rows[0].confidence, expected.confidence);
  EXPECT_EQ(rows[1].state, "acquiring");
  EXPECT_TRUE(std::isnan(rows[1].course_deg));
  EXPECT_TRUE(std::isnan(rows[1].speed_kn));
  EXPECT_TRUE(std::isnan(rows[1].cpa_m));
  EXPECT_TRUE(std::isnan(rows[1].tcpa_s));
  EXPECT_DOUBLE_EQ(rows[1].range_m, expected.range_m);
}

TEST(TrackCsv, UnknownValuesAreEmptyFields) {
  TrackRow row = ExampleRow();
  row.course_deg = std::nan("");
  std::ostringstream out;
  WriteTrackCsvRow(out, row);
  EXPECT_THAT(out.str(), HasSubstr(",-1489.75,,14.250,"));
}

TEST(TrackCsv, BadFieldNamesFileLineAndColumn) {
  const std::string message =
      ErrorOf(std::string(kHeader) + "\n" + "0,0.0,1,tracking,1000,5,87,996,90,10,50,60,100,1\n" +
              "1,0.1,1,tracking,1000,5,87,abc,90,10,50,60,100,1\n");
  EXPECT_THAT(message, HasSubstr("bad.csv: line 3, column 8 (z_m): 'abc' is not a number"));
}

TEST(TrackCsv, BadStateAndIdAreNamed) {
  EXPECT_THAT(ErrorOf(std::string(kHeader) + "\n0,0.0,1,tracked,1,2,3,4,5,6,7,8,9,1\n"),
              HasSubstr("line 2, column 4 (state): 'tracked' is not acquiring, tracking or lost"));
  EXPECT_THAT(ErrorOf(std::string(kHeader) + "\n0,0.0,1.5,lost,1,2,3,4,5,6,7,8,9,1\n"),
              HasSubstr("line 2, column 3 (id): '1.5' is not a whole number"));
  // time_s is required: an empty field is an error, not NaN.
  EXPECT_THAT(ErrorOf(std::string(kHeader) + "\n0,,1,lost,1,2,3,4,5,6,7,8,9,1\n"),
              HasSubstr("column 2 (time_s): '' is not a number"));
}

TEST(TrackCsv, WrongFieldCountAndHeaderAreNamed) {
  EXPECT_THAT(ErrorOf(std::string(kHeader) + "\n0,0.0,1,lost,1,2,3\n"),
              HasSubstr("bad.csv: line 2: 7 fields, expected 14"));
  EXPECT_THAT(ErrorOf("frame,time_s,u_px\n"),
              HasSubstr("bad.csv: line 1: expected the tracks header"));
  EXPECT_THAT(ErrorOf(""), HasSubstr("line 1"));
}

TEST(TrackCsv, MissingFileIsNamed) {
  try {
    ReadTrackCsv("/nonexistent/tracks.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/tracks.csv: tracks file not found"));
  }
}

TEST(TrackCsv, WindowsLineEndsAreRead) {
  const fs::path path = TempFile("crlf.csv");
  std::ofstream(path) << kHeader << "\r\n0,0.0,3,lost,1,2,3,4,,6,7,8,9,1\r\n";
  const std::vector<TrackRow> rows = ReadTrackCsv(path.string());
  fs::remove(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].id, 3);
  EXPECT_TRUE(std::isnan(rows[0].course_deg));
  EXPECT_DOUBLE_EQ(rows[0].confidence, 1.0);
}

}  // namespace
}  // namespace lookout
