#include "core/calib/surveyed_points.h"

#include "core/util/check.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace lookout {
namespace {

std::string ErrorOf(const std::string& csv) {
  try {
    ParseSurveyedPoints(csv, "points.csv");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SurveyedPoints, ReadsColumnsInAnyOrderWithOptionalNames) {
  const auto p = ParseSurveyedPoints(
      "# surveyed 2026-12-01\nv_px,u_px,z_m,y_m,x_m,name,note\n1,2,3,4,5,pier "
      "end,x\n\n6,7,8,9,10,,\n",
      "points.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "pier end");
  EXPECT_EQ(p[0].position_m, Eigen::Vector3d(5, 4, 3));
  EXPECT_EQ(p[0].pixel, Eigen::Vector2d(2, 1));
  EXPECT_EQ(p[1].name, "#2");
}

TEST(SurveyedPoints, InfinityAndTextAfterANulAreNoNumbers) {
  // Found by fuzzing (tests/fuzz/findings/surveyed_csv): strtod read "1E376" as infinity and
  // stopped at a NUL.
  EXPECT_NE(ErrorOf("x_m,y_m,z_m,u_px,v_px\n1,2,1E376,4,5\n").find("'1E376' is not a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf("x_m,y_m,z_m,u_px,v_px\n1,2,inf,4,5\n").find("'z_m': 'inf' is not finite"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string("x_m,y_m,z_m,u_px,v_px\n1,2,3,4,5\0x\n", 34))
                .find("'v_px': '5\\x00x' is not a number"),
            std::string::npos);
  EXPECT_EQ(ParseSurveyedPoints("x_m,y_m,z_m,u_px,v_px\n+1,2,3,4,5\n", "p.csv")[0].position_m.x(),
            1.0);
}

TEST(SurveyedPoints, NamesTheFileLineAndColumnOfBadInput) {
  EXPECT_NE(ErrorOf("x_m,y_m,z_m,u_px\n1,2,3,4\n").find("points.csv: column 'v_px' missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf("x_m,y_m,z_m,u_px,v_px\n1,2,3,4,5\n1,2,x3,4,5\n")
                .find("points.csv:3: column 'z_m': 'x3' is not a number"),
            std::string::npos)
      << ErrorOf("x_m,y_m,z_m,u_px,v_px\n1,2,3,4,5\n1,2,x3,4,5\n");
  EXPECT_NE(
      ErrorOf("x_m,y_m,z_m,u_px,v_px\n1,2,3,4\n").find("points.csv:2: column 'v_px' is empty"),
      std::string::npos);
  EXPECT_THROW(LoadSurveyedPoints("/nonexistent/points.csv"), Error);
}

TEST(Survey, ReadsPositionsWithoutPixels) {
  const auto p = ParseSurvey("name,x_m,y_m,z_m,u_px\npier,1,2,3,\n", "survey.csv");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].position_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p[0].pixel, Eigen::Vector2d::Zero());
  try {
    ParseSurvey("name,x_m,z_m\npier,1,3\n", "survey.csv");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("survey.csv: column 'y_m' missing"), std::string::npos)
        << e.what();
  }
}

TEST(SurveyedPoints, SavesWhatItLoads) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "lookout_points_test.csv").string();
  std::vector<SurveyedPoint> p(2);
  p[0] = {"a", {1.25, -2.5, 300.125}, {10.0625, 20.5}};
  p[1] = {"b", {4, 5, 6}, {7, 8}};
  SaveSurveyedPoints(p, path);
  const auto q = LoadSurveyedPoints(path);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0].name, "a");
  EXPECT_EQ(q[0].position_m, p[0].position_m);
  EXPECT_EQ(q[0].pixel, p[0].pixel);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lookout
