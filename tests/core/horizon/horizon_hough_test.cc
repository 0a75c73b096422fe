// Hough peaks of synthetic straight edges whose angle and offset are known (Eq. 7-11).
#include "core/horizon/horizon_hough.h"

#include "core/horizon/horizon_edges.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

namespace lookout {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
const cv::Size kCoarse(320, 240);

// Row of the line r = -(x - xc) sin θ + (y - yc) cos θ at column x (Eq. 7-11).
double RowOnLine(double theta_deg, double r, double x) {
  const double t = theta_deg * kDegToRad;
  const double xc = (kCoarse.width - 1) / 2.0, yc = (kCoarse.height - 1) / 2.0;
  return yc + (r + (x - xc) * std::sin(t)) / std::cos(t);
}

// One edge pixel per column in [x_from, x_to), at the row nearest the line, as thin edges are.
void AddLine(double theta_deg, double r, int x_from, int x_to, int polarity, HorizonEdges* edges) {
  for (int x = x_from; x < x_to; ++x) {
    HorizonEdgePixel e;
    e.x = static_cast<float>(x);
    e.y = static_cast<float>(std::round(RowOnLine(theta_deg, r, x)));
    e.theta_rad = static_cast<float>(theta_deg * kDegToRad);
    e.polarity = polarity;
    edges->pixels.push_back(e);
  }
}

TEST(HoughSeaSkyLines, PeakOfOneLineIsItsCell) {
  // 320 pixels on θH = 2°, r = -40 (both on the grid): the peak is at θH 2° and within one
  // cell in r, with all 320 votes in its three-cell sum, covering every column.
  HorizonEdges edges;
  AddLine(2.0, -40.0, 0, kCoarse.width, 1, &edges);
  const auto peaks = HoughSeaSkyLines(edges, kCoarse, SeaSkyLineOptions{}, 4);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(peaks[0].theta_rad, 2.0 * kDegToRad, 1e-9);
  EXPECT_NEAR(peaks[0].r, -40.0, 1.0);
  EXPECT_EQ(peaks[0].votes, 320);
  EXPECT_NEAR(peaks[0].coverage, 1.0, 1e-9);
  EXPECT_EQ(peaks[0].polarity, 1);
  EXPECT_NEAR(peaks[0].SlopeDvDu(), std::tan(2.0 * kDegToRad), 1e-12);
}

TEST(HoughSeaSkyLines, PeakOfARenderedHorizonWithinOneCell) {
  // A bright sky (190) over a dark sea (70) meeting on θH = 4.3°, r = -20.3, rendered with
  // area coverage; edges by DetectHorizonEdges. Peak within one cell (0.5°, 1 px), polarity -1.
  const double theta_deg = 4.3, r = -20.3;
  cv::Mat gray(kCoarse, CV_8UC1);
  constexpr int kSub = 16;  // sub-columns per pixel; each sub-column's coverage is exact
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      double sea = 0.0;
      for (int s = 0; s < kSub; ++s) {
        const double line = RowOnLine(theta_deg, r, x - 0.5 + (s + 0.5) / kSub);
        sea += std::clamp(y + 0.5 - line, 0.0, 1.0) / kSub;  // pixel rows [y - 0.5, y + 0.5]
      }
      gray.at<uchar>(y, x) = cv::saturate_cast<uchar>(190.0 - 120.0 * sea);
    }
  }
  const SeaSkyLineOptions options;
  const HorizonEdges edges = DetectHorizonEdges(gray, options);
  ASSERT_GT(edges.pixels.size(), 300u);
  const auto peaks = HoughSeaSkyLines(edges, kCoarse, options, 4);
  ASSERT_FALSE(peaks.empty());
  std::printf("rendered horizon: peak θH error %.3f°, r error %.3f px\n",
              peaks[0].theta_rad / kDegToRad - theta_deg, peaks[0].r - r);
  EXPECT_LE(std::abs(peaks[0].theta_rad - theta_deg * kDegToRad),
            options.theta_step_deg * kDegToRad + 1e-9);
  EXPECT_LE(std::abs(peaks[0].r - r), options.rho_step_px);
  EXPECT_EQ(peaks[0].polarity, -1);
  EXPECT_GT(peaks[0].coverage, 0.9);
}

TEST(HoughSeaSkyLines, TwoLinesRankedByStrength) {
  // A full-width line (θH 2°, r -40, 320 votes) and a half-width one (θH -6°, r 50, 160
  // votes): two peaks, strongest first, each at its own θH and within one cell in r; max_peaks 1
  // keeps the first.
  HorizonEdges edges;
  AddLine(-6.0, 50.0, 80, 240, 1, &edges);
  AddLine(2.0, -40.0, 0, kCoarse.width, 1, &edges);
  const auto peaks = HoughSeaSkyLines(edges, kCoarse, SeaSkyLineOptions{}, 4);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].theta_rad, 2.0 * kDegToRad, 1e-9);
  EXPECT_NEAR(peaks[0].r, -40.0, 1.0);
  EXPECT_EQ(peaks[0].votes, 320);
  EXPECT_NEAR(peaks[1].theta_rad, -6.0 * kDegToRad, 0.5 * kDegToRad + 1e-9);
  EXPECT_NEAR(peaks[1].r, 50.0, 1.0);
  EXPECT_EQ(peaks[1].votes, 160);
  const auto first = HoughSeaSkyLines(edges, kCoarse, SeaSkyLineOptions{}, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].votes, 320);
}

TEST(HoughSeaSkyLines, PolaritiesVoteApart) {
  // One full-width line (θH 1°, r 10) whose pixels alternate in polarity: each accumulator
  // holds 160 of the votes, so two peaks of 160 on the line, one of each polarity.
  HorizonEdges edges;
  AddLine(1.0, 10.0, 0, kCoarse.width, 1, &edges);
  for (size_t i = 1; i < edges.pixels.size(); i += 2) edges.pixels[i].polarity = -1;
  const auto peaks = HoughSeaSkyLines(edges, kCoarse, SeaSkyLineOptions{}, 4);
  ASSERT_EQ(peaks.size(), 2u);
  for (const HoughPeak& p : peaks) {
    EXPECT_EQ(p.votes, 160);
    EXPECT_NEAR(p.theta_rad, 1.0 * kDegToRad, 0.5 * kDegToRad + 1e-9);
    EXPECT_NEAR(p.r, 10.0, 1.0);
    EXPECT_NEAR(p.coverage, 0.5, 1e-9);
  }
  EXPECT_NE(peaks[0].polarity, peaks[1].polarity);
}

TEST(HoughSeaSkyLines, HalfWidthLineWithinOneCell) {
  // 160 columns of θH 1°, r 10 in the left half, the middle or the right half (a ship hides
  // the rest of the horizon): the peak within one cell (0.5°, 1 px) of the line.
  for (int from : {0, 80, 160}) {
    HorizonEdges edges;
    AddLine(1.0, 10.0, from, from + 160, 1, &edges);
    const auto peaks = HoughSeaSkyLines(edges, kCoarse, SeaSkyLineOptions{}, 4);
    ASSERT_FALSE(peaks.empty());
    EXPECT_EQ(peaks[0].votes, 160);
    EXPECT_NEAR(peaks[0].theta_rad, 1.0 * kDegToRad, 0.5 * kDegToRad + 1e-9) << "from " << from;
    EXPECT_NEAR(peaks[0].r, 10.0, 1.0) << "from " << from;
  }
}

}  // namespace
}  // namespace lookout
