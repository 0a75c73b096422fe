#include "core/util/parameters.h"

#include "core/track/tracker.h"
#include "core/util/check.h"

#include <gtest/gtest.h>

namespace lookout {
namespace {

enum class Mode { kSlow, kFast };
struct Inner {
  double gain = 0.5;
};
struct Options {
  int count = 3;
  bool enabled = true;
  Mode mode = Mode::kSlow;
  Inner inner;
};

const ParameterTable<Inner>& InnerTable() {
  static const ParameterTable<Inner> t = ParameterTable<Inner>().Double(
      "gain", "A gain", "", 0.0, 1.0, [](Inner& o) -> double& { return o.gain; });
  return t;
}

const ParameterTable<Options>& Table() {
  static const ParameterTable<Options> t =
      ParameterTable<Options>()
          .Int("count", "How many", "", 1, 10, [](Options& o) -> int& { return o.count; })
          .Bool("enabled", "On or off", [](Options& o) -> bool& { return o.enabled; })
          .Choice("mode", "Speed", {"slow", "fast"}, [](Options& o) -> Mode& { return o.mode; })
          .Nest("inner.", InnerTable(), [](Options& o) -> Inner& { return o.inner; });
  return t;
}

TEST(ParameterTable, ReadsNestedYamlAndKeepsDefaults) {
  const Options o =
      ParseParameters(Table(), "count: 7\nmode: fast\ninner: {gain: 0.25}\n", "test.yaml");
  EXPECT_EQ(o.count, 7);
  EXPECT_EQ(o.mode, Mode::kFast);
  EXPECT_DOUBLE_EQ(o.inner.gain, 0.25);
  EXPECT_TRUE(o.enabled);  // not in the file: default
}

TEST(ParameterTable, FormatThenParseRoundTrips) {
  Options o;
  o.count = 9;
  o.enabled = false;
  o.mode = Mode::kFast;
  o.inner.gain = 0.125;
  const Options back = ParseParameters(Table(), FormatParameters(Table(), o), "round-trip");
  EXPECT_EQ(back.count, 9);
  EXPECT_FALSE(back.enabled);
  EXPECT_EQ(back.mode, Mode::kFast);
  EXPECT_DOUBLE_EQ(back.inner.gain, 0.125);
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseParameters(Table(), yaml, "opts.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterTable, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(ErrorOf("count: 3\ncolour: red\n"), "opts.yaml:2: colour: unknown key");
  EXPECT_EQ(ErrorOf("count: 11\n"), "opts.yaml:1: count must be in [1, 10], got 11");
  EXPECT_EQ(ErrorOf("count: 2.5\n"), "opts.yaml:1: count: expected an integer, got '2.5'");
  EXPECT_EQ(ErrorOf("mode: medium\n"), "opts.yaml:1: mode: expected a valid value, got 'medium'");
  EXPECT_EQ(ErrorOf("inner:\n  gain: 2\n"), "opts.yaml:2: inner.gain must be in [0, 1], got 2");
  EXPECT_EQ(ErrorOf("enabled: yes please\n"),
            "opts.yaml:1: enabled: expected a valid value, got 'yes please'");
  // Found by fuzzing (tests/fuzz/findings/options_yaml): yaml-cpp's own exception escaped.
  EXPECT_EQ(ErrorOf("inner:\n  ? gain: 2\n"), "opts.yaml:2: inner.(a key that is not text)");
}

TEST(ParameterTable, CheckRejectsNanAndOutOfRange) {
  Options o;
  o.inner.gain = std::nan("");
  EXPECT_THROW(CheckParameters(Table(), o), Error);
  o.inner.gain = 0.5;
  EXPECT_NO_THROW(CheckParameters(Table(), o));
}

TEST(ParameterTable, SectionReadsOnlyItsKeys) {
  const TrackerOptions t =
      ParseParameters(TrackerParameters(), "channel: red\ntracking:\n  confirm_hits: 8\n", "p.yaml",
                      TrackerOptions{}, "tracking");
  EXPECT_EQ(t.confirm_hits, 8);
}

TEST(TrackerParameters, EveryDefaultIsInRangeAndDescribed) {
  for (const auto& e : TrackerParameters().entries()) {
    EXPECT_EQ(ParameterRangeError(e.info, e.get(TrackerOptions{})), "") << e.info.key;
    EXPECT_FALSE(e.info.description.empty()) << e.info.key;
  }
  EXPECT_NE(TrackerParameters().Find("cluster.max_du_px"), nullptr);
}

}  // namespace
}  // namespace lookout
