// CLEAR-MOT and the identity scores on hand-made sequences whose figures are worked out by
// hand in the comments.
#include "core/eval/mot_metrics.h"

#include "core/util/check.h"

#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lookout {
namespace {

using ::testing::ElementsAre;
using ::testing::Pair;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kA = 1, kB = 2;  // truth identities

// A frame from its truths, hypotheses and the distances of the pairs within the threshold.
MotFrame Frame(std::vector<int> truths, std::vector<int> hypotheses,
               const std::map<std::pair<int, int>, double>& within) {
  MotFrame f;
  f.truth_ids = std::move(truths);
  f.hypothesis_ids = std::move(hypotheses);
  f.distance_m.setConstant(f.truth_ids.size(), f.hypothesis_ids.size(), kInf);
  for (size_t i = 0; i < f.truth_ids.size(); ++i) {
    for (size_t j = 0; j < f.hypothesis_ids.size(); ++j) {
      const auto d = within.find({f.truth_ids[i], f.hypothesis_ids[j]});
      if (d != within.end()) f.distance_m(i, j) = d->second;
    }
  }
  return f;
}

// Two truths A and B, hypotheses 1 to 4, six frames:
//   f0  A-1 1.0, B-2 2.0                     both matched
//   f1  A-1 1.5, A-2 0.5, B-1 0.2, B-2 1.0   the previous pairs are kept (2.5 in all), although
//                                            A-2 + B-1 (0.7) would be nearer: no mismatch
//   f2  hyp 1 gone; A-2 1.0, B-3 1.0         A 1 -> 2 and B 2 -> 3: two mismatches
//   f3  B absent; A-2 2.0, hyp 4 on nothing  one false positive
//   f4  A-2 1.0, hyp 4 on nothing, B alone   one miss, one false positive
//   f5  A-2 1.0, B-3 3.0                     B was last with 3 (f2): no mismatch after a gap
// Σg = 11, Σc = 10, Σm = 1, Σfp = 2, Σmme = 2: MOTA = 1 - 5/11 = 6/11;
// Σd = 3 + 2.5 + 2 + 2 + 1 + 4 = 14.5: MOTP = 1.45.
std::vector<MotFrame> HandSequence() {
  return {Frame({kA, kB}, {1, 2}, {{{kA, 1}, 1.0}, {{kB, 2}, 2.0}}),
          Frame({kA, kB}, {1, 2}, {{{kA, 1}, 1.5}, {{kA, 2}, 0.5}, {{kB, 1}, 0.2}, {{kB, 2}, 1.0}}),
          Frame({kA, kB}, {2, 3}, {{{kA, 2}, 1.0}, {{kB, 3}, 1.0}}),
          Frame({kA}, {2, 4}, {{{kA, 2}, 2.0}}),
          Frame({kA, kB}, {2, 4}, {{{kA, 2}, 1.0}}),
          Frame({kA, kB}, {2, 3}, {{{kA, 2}, 1.0}, {{kB, 3}, 3.0}})};
}

TEST(ComputeClearMot, HandWorkedSequence) {
  const ClearMot m = ComputeClearMot(HandSequence());
  EXPECT_EQ(m.truth, 11);
  EXPECT_EQ(m.matches, 10);
  EXPECT_EQ(m.misses, 1);
  EXPECT_EQ(m.false_positives, 2);
  EXPECT_EQ(m.switches, 2);
  // Both in f2: A from 1 to 2, B from 2 to 3.
  ASSERT_EQ(m.switch_events.size(), 2u);
  EXPECT_EQ(m.switch_events[0].frame, 2u);
  EXPECT_EQ(m.switch_events[0].truth_id, kA);
  EXPECT_EQ(m.switch_events[0].from_hypothesis, 1);
  EXPECT_EQ(m.switch_events[0].to_hypothesis, 2);
  EXPECT_EQ(m.switch_events[1].frame, 2u);
  EXPECT_EQ(m.switch_events[1].truth_id, kB);
  EXPECT_EQ(m.switch_events[1].from_hypothesis, 2);
  EXPECT_EQ(m.switch_events[1].to_hypothesis, 3);
  EXPECT_NEAR(m.mota, 6.0 / 11.0, 1e-12);
  EXPECT_NEAR(m.distance_sum_m, 14.5, 1e-12);
  EXPECT_NEAR(m.motp_m, 1.45, 1e-12);
}

TEST(ComputeClearMot, PerfectAndEmpty) {
  std::vector<MotFrame> frames;
  for (int f = 0; f < 5; ++f) frames.push_back(Frame({kA}, {9}, {{{kA, 9}, 0.0}}));
  const ClearMot m = ComputeClearMot(frames);
  EXPECT_DOUBLE_EQ(m.mota, 1.0);
  EXPECT_DOUBLE_EQ(m.motp_m, 0.0);
  // Hypotheses only: MOTA is undefined (no truth), every hypothesis a false positive.
  const ClearMot none = ComputeClearMot({Frame({}, {3}, {})});
  EXPECT_TRUE(std::isnan(none.mota));
  EXPECT_TRUE(std::isnan(none.motp_m));
  EXPECT_EQ(none.false_positives, 1);
}

TEST(ComputeClearMot, FalsePositivesCanMakeItNegative) {
  // One truth matched in 2 frames, three hypotheses on nothing in each: 1 - 6/2 = -2.
  std::vector<MotFrame> frames(2, Frame({kA}, {1, 2, 3, 4}, {{{kA, 1}, 0.0}}));
  EXPECT_DOUBLE_EQ(ComputeClearMot(frames).mota, -2.0);
}

TEST(ComputeClearMot, RejectsAMisshapenFrame) {
  MotFrame f = Frame({kA}, {1}, {});
  f.distance_m.resize(2, 1);
  EXPECT_THROW(ComputeClearMot({f}), Error);
}

// The same sequence: truth detections A 6 + B 5 = 11; hypothesis detections 1: 2, 2: 6,
// 3: 2, 4: 2 = 12. Frames within the threshold: A-1 2 (f0, f1), A-2 5 (f1-f5), B-1 1 (f1),
// B-2 2 (f0, f1), B-3 2 (f2, f5). Best: A-2 + B-3 = 7 (A-2 + B-1 6, A-1 + B-2 4, A-1 + B-3
// 4). IDTP 7, IDFN 4, IDFP 5: IDP 7/12, IDR 7/11, IDF1 14/23.
TEST(ComputeIdentityScores, HandWorkedSequence) {
  const IdentityScores s = ComputeIdentityScores(HandSequence());
  EXPECT_EQ(s.truth, 11);
  EXPECT_EQ(s.hypotheses, 12);
  EXPECT_EQ(s.idtp, 7);
  EXPECT_EQ(s.idfn, 4);
  EXPECT_EQ(s.idfp, 5);
  EXPECT_NEAR(s.idp, 7.0 / 12.0, 1e-12);
  EXPECT_NEAR(s.idr, 7.0 / 11.0, 1e-12);
  EXPECT_NEAR(s.idf1, 14.0 / 23.0, 1e-12);
  EXPECT_THAT(s.assignment, ElementsAre(Pair(kA, 2), Pair(kB, 3)));
}

// Where taking the largest overlap first goes wrong. A is present in frames 0-18, B in 0-7;
// hypothesis 1 (frames 0-9) lies within both A and B, hypothesis 2 (frames 10-18) within A.
// Overlaps A-1 10, A-2 9, B-1 8. Greedy: A-1, then B has nothing left: IDTP 10. Global:
// A-2 + B-1 = 17. Truth 19 + 8 = 27, hypotheses 10 + 9 = 19: IDF1 = 34/46, IDP 17/19,
// IDR 17/27.
TEST(ComputeIdentityScores, GlobalAssignmentBeatsGreedy) {
  std::vector<MotFrame> frames;
  for (int f = 0; f < 19; ++f) {
    std::vector<int> truths = {kA};
    if (f < 8) truths.push_back(kB);
    const int hyp = f < 10 ? 1 : 2;
    frames.push_back(Frame(truths, {hyp}, {{{kA, hyp}, 5.0}, {{kB, hyp}, 7.0}}));
  }
  const IdentityScores s = ComputeIdentityScores(frames);
  EXPECT_EQ(s.idtp, 17);
  EXPECT_NEAR(s.idf1, 34.0 / 46.0, 1e-12);
  EXPECT_NEAR(s.idp, 17.0 / 19.0, 1e-12);
  EXPECT_NEAR(s.idr, 17.0 / 27.0, 1e-12);
  EXPECT_THAT(s.assignment, ElementsAre(Pair(kA, 2), Pair(kB, 1)));
  // CLEAR-MOT on the same frames: A keeps 1 until it goes, then 2 (one mismatch); B is missed
  // from frame 0 on (1 is A's, kept): Σg 27, Σm 8, Σfp 0, Σmme 1: MOTA = 1 - 9/27.
  const ClearMot m = ComputeClearMot(frames);
  EXPECT_EQ(m.misses, 8);
  EXPECT_EQ(m.switches, 1);
  EXPECT_NEAR(m.mota, 1.0 - 9.0 / 27.0, 1e-12);
}

TEST(ComputeIdentityScores, Empty) {
  const IdentityScores s = ComputeIdentityScores({});
  EXPECT_TRUE(std::isnan(s.idf1));
  EXPECT_TRUE(std::isnan(s.idp));
  EXPECT_TRUE(std::isnan(s.idr));
  // Truth only: recall 0, precision unknown, IDF1 0.
  const IdentityScores t = ComputeIdentityScores({Frame({kA}, {}, {})});
  EXPECT_DOUBLE_EQ(t.idf1, 0.0);
  EXPECT_DOUBLE_EQ(t.idr, 0.0);
  EXPECT_TRUE(std::isnan(t.idp));
}

}  // namespace
}  // namespace lookout
