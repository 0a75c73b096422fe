// Pre-processing: Eq. (8-1) channels, the smoothing filters of ch. 5 and their band versions,
// and the colour adjustment of Eq. (3-1). Expected values are computed by hand or by a naive
// reference written here, never taken from the code under test.
#include "core/image/preprocess.h"

#include "core/sim/frame_renderer.h"
#include "core/util/check.h"
#include "core/util/resources.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

bool Identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

cv::Mat RandomImage(int rows, int cols, int type, uint64_t seed) {
  cv::Mat image(rows, cols, type);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  return image;
}

// A natural-ish sea image: sky and sea gradients, a dark hull, sensor noise.
cv::Mat SeaLikeImage(int rows, int cols, double gain, uint64_t seed) {
  cv::Mat image(rows, cols, CV_8UC3);
  const int horizon = rows * 2 / 5;
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const double t = y < horizon ? double(y) / horizon : double(y - horizon) / (rows - horizon);
      cv::Vec3d bgr = y < horizon ? cv::Vec3d(230 - 40 * t, 200 - 30 * t, 170 - 40 * t)
                                  : cv::Vec3d(140 - 60 * t, 110 - 50 * t, 60 - 30 * t);
      if (y > horizon - 12 && y < horizon + 6 && x > cols / 3 && x < cols / 2) bgr = {40, 40, 45};
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uint8_t>(gain * bgr[0]),
                                            cv::saturate_cast<uint8_t>(gain * bgr[1]),
                                            cv::saturate_cast<uint8_t>(gain * bgr[2]));
    }
  }
  cv::Mat noise(rows, cols, CV_16SC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6);
  cv::Mat noisy;
  cv::add(image, noise, noisy, cv::noArray(), CV_8UC3);
  return noisy;
}

// ---- ExtractChannel, Eq. (8-1) ----

TEST(ExtractChannel, RedIsTheThirdBgrChannel) {
  cv::Mat bgr(1, 2, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = {10, 20, 30};
  bgr.at<cv::Vec3b>(0, 1) = {200, 100, 7};
  const cv::Mat red = ExtractChannel(bgr, DetectionChannel::kRed);
  ASSERT_EQ(red.type(), CV_8UC1);
  EXPECT_EQ(red.at<uint8_t>(0, 0), 30);
  EXPECT_EQ(red.at<uint8_t>(0, 1), 7);
}

TEST(ExtractChannel, GrayIsEq81OnHandComputedPixels) {
  cv::Mat bgr(1, 7, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = {0, 0, 255};      // 0.3 * 255 = 76.5 -> 77 (cvtColor gives 76)
  bgr.at<cv::Vec3b>(0, 1) = {0, 255, 0};      // 0.59 * 255 = 150.45 -> 150
  bgr.at<cv::Vec3b>(0, 2) = {255, 0, 0};      // 0.11 * 255 = 28.05 -> 28
  bgr.at<cv::Vec3b>(0, 3) = {255, 255, 255};  // weights sum to 1 -> 255
  bgr.at<cv::Vec3b>(0, 4) = {30, 20, 10};     // 0.3*10 + 0.59*20 + 0.11*30 = 18.1 -> 18
  bgr.at<cv::Vec3b>(0, 5) = {200, 150, 100};  // 30 + 88.5 + 22 = 140.5 -> 141
  bgr.at<cv::Vec3b>(0, 6) = {90, 60, 150};    // 45 + 35.4 + 9.9 = 90.3 -> 90
  const cv::Mat gray = ExtractChannel(bgr, DetectionChannel::kGray);
  ASSERT_EQ(gray.type(), CV_8UC1);
  const std::vector<int> expected = {77, 150, 28, 255, 18, 141, 90};
  for (int x = 0; x < 7; ++x) EXPECT_EQ(gray.at<uint8_t>(0, x), expected[x]) << "pixel " << x;

  cv::Mat cvt;
  cv::cvtColor(bgr, cvt, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cvt.at<uint8_t>(0, 0), 76) << "cvtColor's weights differ from Eq. (8-1)";
}

TEST(ExtractChannel, GrayIsEq81ForEveryColour) {
  // All 2^24 colours, one 256x256 (G, B) image per red value, against the formula in doubles.
  cv::Mat bgr(256, 256, CV_8UC3);
  int mismatches = 0;
  for (int r = 0; r < 256; ++r) {
    for (int g = 0; g < 256; ++g) {
      for (int b = 0; b < 256; ++b) bgr.at<cv::Vec3b>(g, b) = cv::Vec3b(b, g, r);
    }
    const cv::Mat gray = ExtractChannel(bgr, DetectionChannel::kGray);
    for (int g = 0; g < 256; ++g) {
      for (int b = 0; b < 256; ++b) {
        // (30 R + 59 G + 11 B) is exact in a double; its tenth-of-a-percent grid is far from
        // any rounding boundary but the exact halves, which are representable.
        const int expected =
            static_cast<int>(std::floor((30.0 * r + 59.0 * g + 11.0 * b) / 100.0 + 0.5));
        if (gray.at<uint8_t>(g, b) != expected && ++mismatches < 5) {
          ADD_FAILURE() << "R " << r << " G " << g << " B " << b << ": got "
                        << int(gray.at<uint8_t>(g, b)) << ", Eq. (8-1) gives " << expected;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(ExtractChannel, GrayEqualizedIsEq81ThenEqualizeHist) {
  const cv::Mat bgr = SeaLikeImage(60, 80, 0.5, 1);  // dim: a narrow histogram
  cv::Mat expected;
  cv::equalizeHist(ExtractChannel(bgr, DetectionChannel::kGray), expected);
  const cv::Mat equalized = ExtractChannel(bgr, DetectionChannel::kGrayEqualized);
  EXPECT_TRUE(Identical(equalized, expected));
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(equalized, &lo, &hi);
  EXPECT_EQ(hi, 255.0);
}

TEST(ExtractChannel, RejectsAnImageThatIsNotBgr) {
  EXPECT_THROW(ExtractChannel(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), DetectionChannel::kGray),
               Error);
  EXPECT_THROW(ExtractChannel(cv::Mat(), DetectionChannel::kRed), Error);
  EXPECT_THROW(ExtractChannel(cv::Mat(4, 4, CV_16UC3, cv::Scalar(0)), DetectionChannel::kRed),
               Error);
}

// ---- Smoothing, ch. 5 ----

SmoothingOptions Method(Smoothing method) {
  SmoothingOptions options;
  options.method = method;
  return options;
}

TEST(Smooth, NoneCopies) {
  const cv::Mat image = RandomImage(9, 11, CV_8UC3, 2);
  const cv::Mat out = Smooth(image, Method(Smoothing::kNone));
  EXPECT_TRUE(Identical(out, image));
  EXPECT_NE(out.data, image.data);
}

TEST(Smooth, GaussianOnAnImpulseIsTheFig53Mask) {
  // 240 = 15 * 16, so every mask value times the impulse is a whole grey level.
  for (int type : {CV_8UC1, CV_8UC3}) {
    cv::Mat image(9, 9, type, cv::Scalar::all(0));
    image.at<uint8_t>(4, 4 * image.channels()) = 240;  // first channel only
    const cv::Mat out = Smooth(image, Method(Smoothing::kGaussian3));
    const int mask[3][3] = {{1, 2, 1}, {2, 4, 2}, {1, 2, 1}};
    for (int y = 0; y < 9; ++y) {
      for (int x = 0; x < 9 * image.channels(); ++x) {
        const int col = x / image.channels(), c = x % image.channels();
        const bool inside = c == 0 && std::abs(y - 4) <= 1 && std::abs(col - 4) <= 1;
        const int expected = inside ? 15 * mask[y - 3][col - 3] : 0;
        EXPECT_EQ(out.at<uint8_t>(y, x), expected) << "row " << y << " col " << col << " ch " << c;
      }
    }
  }
}

// Fig. 5-3 by definition: integer sum, rounded half up, BORDER_REFLECT_101 (…cb|abcd|cb…).
cv::Mat NaiveGaussian3(const cv::Mat& image) {
  const auto reflect = [](int i, int n) { return i < 0 ? -i : i >= n ? 2 * n - 2 - i : i; };
  const int mask[3] = {1, 2, 1};
  cv::Mat out(image.size(), image.type());
  const int cn = image.channels();
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      for (int c = 0; c < cn; ++c) {
        int sum = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int yy = reflect(y + dy, image.rows), xx = reflect(x + dx, image.cols);
            sum += mask[dy + 1] * mask[dx + 1] * image.ptr<uint8_t>(yy)[xx * cn + c];
          }
        }
        out.ptr<uint8_t>(y)[x * cn + c] = static_cast<uint8_t>((sum + 8) / 16);
      }
    }
  }
  return out;
}

TEST(Smooth, GaussianMatchesFig53WithReflect101Borders) {
  // Odd widths exercise both OpenCV's vector lanes and its scalar tail.
  for (int type : {CV_8UC1, CV_8UC3}) {
    for (cv::Size size : {cv::Size(37, 13), cv::Size(130, 21)}) {
      const cv::Mat image = RandomImage(size.height, size.width, type, 3);
      EXPECT_TRUE(Identical(Smooth(image, Method(Smoothing::kGaussian3)), NaiveGaussian3(image)))
          << cv::typeToString(type) << " " << size;
    }
  }
}

TEST(Smooth, MultiScaleGaussianTwoPassesIsTheBinomial5x5OnAnImpulse) {
  // Pass 1 turns 255 into 16 * (Fig. 5-3 mask) (255 * 4 / 16 = 63.75 -> 64, ...), which pass 2
  // maps exactly to [1 4 6 4 1]^T [1 4 6 4 1]: round(255 * binomial / 256) for every tap.
  cv::Mat image(11, 11, CV_8UC1, cv::Scalar(0));
  image.at<uint8_t>(5, 5) = 255;
  SmoothingOptions options = Method(Smoothing::kMultiScaleGaussian);
  options.gaussian_passes = 2;
  const cv::Mat out = Smooth(image, options);
  const int binomial[5] = {1, 4, 6, 4, 1};
  for (int y = 0; y < 11; ++y) {
    for (int x = 0; x < 11; ++x) {
      const bool inside = std::abs(y - 5) <= 2 && std::abs(x - 5) <= 2;
      const int tap = inside ? binomial[y - 3] * binomial[x - 3] : 0;
      EXPECT_EQ(out.at<uint8_t>(y, x), tap) << "row " << y << " col " << x;
      EXPECT_EQ(tap, static_cast<int>(std::lround(255.0 * tap / 256.0)));
    }
  }
}

TEST(Smooth, MultiScaleGaussianIsRepeatedGaussian) {
  const cv::Mat image = RandomImage(30, 41, CV_8UC3, 4);
  SmoothingOptions options = Method(Smoothing::kMultiScaleGaussian);
  options.gaussian_passes = 4;
  cv::Mat expected = image;
  for (int pass = 0; pass < 4; ++pass) expected = NaiveGaussian3(expected);
  EXPECT_TRUE(Identical(Smooth(image, options), expected));
}

TEST(Smooth, MedianRemovesSaltImpulses) {
  cv::Mat image(21, 21, CV_8UC1, cv::Scalar(100));
  image.at<uint8_t>(10, 10) = 255;
  image(cv::Rect(4, 4, 2, 2)).setTo(255);  // a 2x2 glint: 4 of 49 samples
  image.at<uint8_t>(0, 20) = 255;          // in a corner, where the border is replicated
  image.at<uint8_t>(15, 3) = 0;            // and pepper
  const cv::Mat out = Smooth(image, Method(Smoothing::kMedian7));
  EXPECT_TRUE(Identical(out, cv::Mat(21, 21, CV_8UC1, cv::Scalar(100))));
}

TEST(Smooth, BilateralPreservesAStepEdgeThatGaussianSmears) {
  // Sea 60, hull 180, step between columns 19 and 20. With σr = 25, a 120-level difference
  // weighs exp(-0.5 * 4.8^2) = 1e-5: the other side of the edge hardly counts.
  for (int type : {CV_8UC1, CV_8UC3}) {
    cv::Mat image(40, 40, type, cv::Scalar::all(60));
    image.colRange(20, 40).setTo(cv::Scalar::all(180));
    cv::Mat bilateral, gaussian;
    cv::extractChannel(Smooth(image, Method(Smoothing::kBilateral)), bilateral, 0);
    cv::extractChannel(Smooth(image, Method(Smoothing::kGaussian3)), gaussian, 0);
    for (int y = 0; y < 40; ++y) {
      EXPECT_NEAR(bilateral.at<uint8_t>(y, 19), 60, 2) << "row " << y;
      EXPECT_NEAR(bilateral.at<uint8_t>(y, 20), 180, 2) << "row " << y;
      // Fig. 5-3 blends a quarter of the other side in: 90 and 150.
      EXPECT_EQ(gaussian.at<uint8_t>(y, 19), 90);
      EXPECT_EQ(gaussian.at<uint8_t>(y, 20), 150);
    }
  }
}

TEST(Smooth, BilateralReducesNoiseOnAFlatPatch) {
  cv::Mat noise(80, 80, CV_16SC1);
  cv::RNG rng(5);
  rng.fill(noise, cv::RNG::NORMAL, 0, 8);
  cv::Mat image;
  cv::add(cv::Mat(80, 80, CV_8UC1, cv::Scalar(128)), noise, image, cv::noArray(), CV_8UC1);
  const cv::Mat out = Smooth(image, Method(Smoothing::kBilateral));
  cv::Scalar mean_in, sd_in, mean_out, sd_out;
  const cv::Rect inner(10, 10, 60, 60);
  cv::meanStdDev(image(inner), mean_in, sd_in);
  cv::meanStdDev(out(inner), mean_out, sd_out);
  EXPECT_NEAR(sd_in[0], 8.0, 0.5);
  EXPECT_LT(sd_out[0] * sd_out[0], 0.1 * sd_in[0] * sd_in[0]);  // variance down tenfold
  EXPECT_NEAR(mean_out[0], mean_in[0], 0.5);                    // and no bias
}

std::vector<SmoothingOptions> EveryMethod() {
  std::vector<SmoothingOptions> all;
  for (Smoothing method : {Smoothing::kNone, Smoothing::kGaussian3, Smoothing::kMultiScaleGaussian,
                           Smoothing::kMedian7, Smoothing::kBilateral}) {
    all.push_back(Method(method));
  }
  SmoothingOptions deep = Method(Smoothing::kMultiScaleGaussian);
  deep.gaussian_passes = 8;
  all.push_back(deep);
  for (int diameter : {3, 15}) {
    SmoothingOptions bilateral = Method(Smoothing::kBilateral);
    bilateral.bilateral_diameter_px = diameter;
    bilateral.bilateral_sigma_space = diameter / 2.0;
    all.push_back(bilateral);
  }
  return all;
}

std::string Describe(const SmoothingOptions& o) {
  return "method " + std::to_string(static_cast<int>(o.method)) + " passes " +
         std::to_string(o.gaussian_passes) + " d " + std::to_string(o.bilateral_diameter_px);
}

TEST(Smooth, BandEqualsTheFullFrameRowsForEveryMethod) {
  // 61 rows: bands in the middle, at the top and bottom, narrower than the margin, one row.
  const std::vector<cv::Range> bands = {{20, 35}, {0, 10},  {50, 61}, {1, 3},
                                        {58, 60}, {30, 31}, {0, 61},  {12, 12}};
  for (int type : {CV_8UC1, CV_8UC3}) {
    const cv::Mat image = RandomImage(61, 83, type, 6);
    for (const SmoothingOptions& options : EveryMethod()) {
      const cv::Mat full = Smooth(image, options);
      for (const cv::Range& band : bands) {
        const cv::Mat banded = Smooth(image, options, band);
        ASSERT_EQ(banded.size(), image.size());
        ASSERT_EQ(banded.type(), image.type());
        const std::string what = cv::typeToString(type) + " " + Describe(options) + " band [" +
                                 std::to_string(band.start) + ", " + std::to_string(band.end) + ")";
        EXPECT_TRUE(Identical(banded.rowRange(band), full.rowRange(band))) << what;
        EXPECT_TRUE(Identical(banded.rowRange(0, band.start), image.rowRange(0, band.start)))
            << what;
        EXPECT_TRUE(Identical(banded.rowRange(band.end, 61), image.rowRange(band.end, 61))) << what;
      }
    }
  }
}

TEST(Smooth, BandOfASimulatedFrameEqualsTheFullFrame) {
  Scenario scenario = LoadScenario(ResourcePath("scenarios/demo.yaml"));
  scenario.rig.camera.width_px = 360;
  scenario.rig.camera.height_px = 240;
  const cv::Mat left = StereoSimulator(scenario).Render(0).frame.left;
  const cv::Mat gray = ExtractChannel(left, DetectionChannel::kGray);
  for (const SmoothingOptions& options : EveryMethod()) {
    for (const cv::Mat& image : {left, gray}) {
      const cv::Range band(90, 150);
      EXPECT_TRUE(Identical(Smooth(image, options, band).rowRange(band),
                            Smooth(image, options).rowRange(band)))
          << Describe(options) << " " << image.channels() << " channels";
    }
  }
}

TEST(Smooth, AViewIsSmoothedAsAWholeImage) {
  // Rows and columns around the view must not leak in, whatever the method.
  const cv::Mat parent = RandomImage(50, 60, CV_8UC3, 7);
  const cv::Mat view = parent(cv::Rect(10, 10, 35, 30));
  for (const SmoothingOptions& options : EveryMethod()) {
    EXPECT_TRUE(Identical(Smooth(view, options), Smooth(view.clone(), options)))
        << Describe(options);
    EXPECT_TRUE(Identical(Smooth(view, options, cv::Range(0, 8)),
                          Smooth(view.clone(), options, cv::Range(0, 8))))
        << Describe(options);
  }
}

TEST(Smooth, RejectsBadImagesAndBands) {
  const SmoothingOptions options;
  const cv::Mat image = RandomImage(10, 10, CV_8UC1, 8);
  EXPECT_THROW(Smooth(cv::Mat(), options), Error);
  EXPECT_THROW(Smooth(cv::Mat(10, 10, CV_8UC4, cv::Scalar::all(0)), options), Error);
  EXPECT_THROW(Smooth(cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)), options), Error);
  EXPECT_THROW(Smooth(image, options, cv::Range(-1, 5)), Error);
  EXPECT_THROW(Smooth(image, options, cv::Range(6, 5)), Error);
  EXPECT_THROW(Smooth(image, options, cv::Range(0, 11)), Error);
  SmoothingOptions bad;
  bad.bilateral_diameter_px = 4;
  EXPECT_THROW(Smooth(image, bad), Error);
}

TEST(SmoothingMarginRows, IsTheFilterRadius) {
  SmoothingOptions options;
  options.method = Smoothing::kNone;
  EXPECT_EQ(SmoothingMarginRows(options), 0);
  options.method = Smoothing::kGaussian3;
  EXPECT_EQ(SmoothingMarginRows(options), 1);
  options.method = Smoothing::kMultiScaleGaussian;
  options.gaussian_passes = 5;
  EXPECT_EQ(SmoothingMarginRows(options), 5);
  options.method = Smoothing::kMedian7;
  EXPECT_EQ(SmoothingMarginRows(options), 3);
  options.method = Smoothing::kBilateral;
  options.bilateral_diameter_px = 11;
  EXPECT_EQ(SmoothingMarginRows(options), 5);
}

// ---- SmoothingOptions::Check ----

std::string CheckMessage(const SmoothingOptions& options) {
  try {
    options.Check();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SmoothingOptions, DefaultsPass) { EXPECT_NO_THROW(SmoothingOptions().Check()); }

TEST(SmoothingOptions, CheckNamesTheBadField) {
  SmoothingOptions o;
  o.bilateral_diameter_px = 4;
  EXPECT_EQ(CheckMessage(o), "smoothing.bilateral_diameter_px must be odd and in [3, 15], got 4");

  struct Bad {
    void (*set)(SmoothingOptions&);
    std::string field;
  };
  const std::vector<Bad> bad = {
      {[](SmoothingOptions& s) { s.method = static_cast<Smoothing>(7); }, "smoothing.method"},
      {[](SmoothingOptions& s) { s.method = static_cast<Smoothing>(-1); }, "smoothing.method"},
      {[](SmoothingOptions& s) { s.gaussian_passes = 1; }, "smoothing.gaussian_passes"},
      {[](SmoothingOptions& s) { s.gaussian_passes = 9; }, "smoothing.gaussian_passes"},
      {[](SmoothingOptions& s) { s.bilateral_diameter_px = 1; }, "smoothing.bilateral_diameter_px"},
      {[](SmoothingOptions& s) { s.bilateral_diameter_px = 17; },
       "smoothing.bilateral_diameter_px"},
      {[](SmoothingOptions& s) { s.bilateral_diameter_px = -3; },
       "smoothing.bilateral_diameter_px"},
      {[](SmoothingOptions& s) { s.bilateral_sigma_color = 0.0; },
       "smoothing.bilateral_sigma_color"},
      {[](SmoothingOptions& s) { s.bilateral_sigma_color = 300.0; },
       "smoothing.bilateral_sigma_color"},
      {[](SmoothingOptions& s) {
         s.bilateral_sigma_color = std::numeric_limits<double>::quiet_NaN();
       },
       "smoothing.bilateral_sigma_color"},
      {[](SmoothingOptions& s) { s.bilateral_sigma_space = -1.0; },
       "smoothing.bilateral_sigma_space"},
      {[](SmoothingOptions& s) { s.bilateral_sigma_space = 51.0; },
       "smoothing.bilateral_sigma_space"},
      {[](SmoothingOptions& s) {
         s.bilateral_sigma_space = std::numeric_limits<double>::infinity();
       },
       "smoothing.bilateral_sigma_space"},
  };
  for (const Bad& b : bad) {
    SmoothingOptions options;
    b.set(options);
    const std::string message = CheckMessage(options);
    EXPECT_EQ(message.rfind(b.field + " must be", 0), 0u) << "got \"" << message << "\"";
  }
}

// ---- AdjustColors, Eq. (3-1) ----

TEST(AdjustColors, Eq31HandComputedValues) {
  // mean_r 100, mean_l 120.
  //   x = 50  < 100: 50 + 20 * 50 / 100 = 60
  //   x = 100 >= 100: 100 + 20 * 155 / 155 = 120
  //   x = 255: 255 + 20 * 0 / 155 = 255;   x = 0: 0 + 0 = 0
  //   x = 200: 200 + 20 * 55 / 155 = 207.1 -> 207
  //   x = 99: 99 + 20 * 99 / 100 = 118.8 -> 119
  const cv::Mat right = (cv::Mat_<uint8_t>(1, 6) << 50, 100, 255, 0, 200, 99);
  const cv::Mat adjusted = AdjustColors(right, cv::Scalar(120), cv::Scalar(100));
  EXPECT_TRUE(Identical(adjusted, (cv::Mat_<uint8_t>(1, 6) << 60, 120, 255, 0, 207, 119)))
      << adjusted;

  // Darkening, mean_r 120 -> mean_l 100:
  //   x = 60: 60 - 20 * 60 / 120 = 50;   x = 200: 200 - 20 * 55 / 135 = 191.85 -> 192
  const cv::Mat darker =
      AdjustColors((cv::Mat_<uint8_t>(1, 2) << 60, 200), cv::Scalar(100), cv::Scalar(120));
  EXPECT_TRUE(Identical(darker, (cv::Mat_<uint8_t>(1, 2) << 50, 192))) << darker;
}

TEST(AdjustColors, EachChannelHasItsOwnCurve) {
  cv::Mat right(1, 1, CV_8UC3);
  right.at<cv::Vec3b>(0, 0) = {50, 50, 200};
  // B: 100 -> 120 (50 -> 60); G: unchanged means (50 -> 50); R: 150 -> 100: 200 >= 150:
  // 200 - 50 * 55 / 105 = 173.8 -> 174.
  const cv::Mat adjusted = AdjustColors(right, cv::Scalar(120, 80, 100), cv::Scalar(100, 80, 150));
  EXPECT_EQ(adjusted.at<cv::Vec3b>(0, 0), cv::Vec3b(60, 50, 174));
}

TEST(AdjustColors, RightMeanOfZeroOr255DoesNotDivideByZero) {
  // mean_r 0: only the upper piece applies, x + 40 (255 - x) / 255: 0 -> 40, 255 -> 255.
  const cv::Mat from_black =
      AdjustColors((cv::Mat_<uint8_t>(1, 2) << 0, 255), cv::Scalar(40), cv::Scalar(0));
  EXPECT_TRUE(Identical(from_black, (cv::Mat_<uint8_t>(1, 2) << 40, 255))) << from_black;
  // mean_r 255: 255 -> mean_l; x = 100 < 255: 100 - 55 * 100 / 255 = 78.4 -> 78.
  const cv::Mat from_white =
      AdjustColors((cv::Mat_<uint8_t>(1, 2) << 255, 100), cv::Scalar(200), cv::Scalar(255));
  EXPECT_TRUE(Identical(from_white, (cv::Mat_<uint8_t>(1, 2) << 200, 78))) << from_white;
}

// Eq. (3-1) in doubles, straight from the dissertation, for the expected means below.
double Eq31(double x, double ml, double mr) {
  return x >= mr ? x + (ml - mr) * (255.0 - x) / (255.0 - mr) : x + (ml - mr) * x / mr;
}

// Mean over `band` of Eq. (3-1) applied to every pixel, unrounded.
cv::Scalar Eq31BandMean(const cv::Mat& right, const cv::Range& band, const cv::Scalar& ml,
                        const cv::Scalar& mr) {
  cv::Scalar sum(0, 0, 0);
  for (int y = band.start; y < band.end; ++y) {
    for (int x = 0; x < right.cols; ++x) {
      const cv::Vec3b v = right.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) sum[c] += Eq31(v[c], ml[c], mr[c]);
    }
  }
  return sum / static_cast<double>(band.size() * right.cols);
}

TEST(AdjustColors, RightBandMeanMovesToTheLeftOne) {
  // The same sea seen by a right camera with 5 % less gain (a realistic mismatch) and its own
  // noise; the band spans sky and sea.
  const cv::Mat left = SeaLikeImage(240, 320, 1.0, 9);
  const cv::Mat right = SeaLikeImage(240, 320, 0.95, 10);
  const cv::Range band(60, 180);
  const cv::Scalar left_mean = BandMean(left, band), right_mean = BandMean(right, band);
  const cv::Scalar adjusted_mean = BandMean(AdjustColors(right, left_mean, right_mean), band);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(left_mean[c] - right_mean[c], 3.5) << "channel " << c;
    EXPECT_NEAR(adjusted_mean[c], left_mean[c], 2.0) << "channel " << c;
  }
}

TEST(AdjustColors, LargeGapsCloseByEq31sOwnAmountOnly) {
  // Eq. (3-1) is not mean-preserving: its pieces have slopes ml / mr below the mean and
  // (255 - ml) / (255 - mr) above it, so the adjusted mean falls short of ml by
  // (slope below - slope above) * E[(x - mr)+]. On a band spanning sky and sea that leaves
  // about a fifth to a third of the gap. The LUT must reproduce Eq. (3-1) (to rounding), and
  // the gap must shrink by that much.
  Scenario scenario = LoadScenario(ResourcePath("scenarios/demo.yaml"));
  scenario.rig.camera.width_px = 360;
  scenario.rig.camera.height_px = 240;
  const SimulatedFrame frame = StereoSimulator(scenario).Render(0);
  for (double gain : {1.0, 0.8}) {  // the simulator's own gain mismatch, then a 20 % darker one
    cv::Mat right;
    frame.frame.right.convertTo(right, CV_8UC3, gain, 0.0);
    const cv::Range band(60, 180);
    const cv::Scalar left_mean = BandMean(frame.frame.left, band);
    const cv::Scalar right_mean = BandMean(right, band);
    const cv::Scalar adjusted_mean = BandMean(AdjustColors(right, left_mean, right_mean), band);
    const cv::Scalar expected = Eq31BandMean(right, band, left_mean, right_mean);
    for (int c = 0; c < 3; ++c) {
      const double gap = left_mean[c] - right_mean[c];
      const double remaining = left_mean[c] - adjusted_mean[c];
      EXPECT_NEAR(adjusted_mean[c], expected[c], 0.5) << "gain " << gain << " channel " << c;
      EXPECT_LE(std::abs(remaining), 0.35 * std::abs(gap) + 0.5)
          << "gain " << gain << " channel " << c;
      if (std::abs(gap) > 5.0) {
        EXPECT_GT(remaining * gap, 0.0) << "under-corrected, never over";
      }
    }
  }
}

TEST(AdjustColors, RejectsBadInput) {
  const cv::Mat right(2, 2, CV_8UC3, cv::Scalar::all(10));
  EXPECT_THROW(AdjustColors(right, cv::Scalar(300, 0, 0), cv::Scalar(10, 10, 10)), Error);
  EXPECT_THROW(AdjustColors(right, cv::Scalar(10, 10, 10), cv::Scalar(10, -1, 10)), Error);
  EXPECT_THROW(AdjustColors(cv::Mat(2, 2, CV_16UC1, cv::Scalar(0)), cv::Scalar(1), cv::Scalar(1)),
               Error);
}

TEST(BandMean, IsTheMeanOfTheBandRows) {
  cv::Mat image(4, 3, CV_8UC3, cv::Scalar(0, 0, 0));
  image.row(1).setTo(cv::Scalar(10, 20, 30));
  image.row(2).setTo(cv::Scalar(30, 40, 50));
  const cv::Scalar mean = BandMean(image, cv::Range(1, 3));
  EXPECT_DOUBLE_EQ(mean[0], 20.0);
  EXPECT_DOUBLE_EQ(mean[1], 30.0);
  EXPECT_DOUBLE_EQ(mean[2], 40.0);
  EXPECT_DOUBLE_EQ(BandMean(image, cv::Range::all())[2], 20.0);
  EXPECT_THROW(BandMean(image, cv::Range(2, 2)), Error);
  EXPECT_THROW(BandMean(image, cv::Range(3, 5)), Error);
}

}  // namespace
}  // namespace lookout
