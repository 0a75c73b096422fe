#include "core/track/template_follower.h"

#include "core/stereo/ssd_matcher.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace lookout {
namespace {

cv::Mat Grey(const cv::Mat& bgr) {
  cv::Mat grey, out;
  if (bgr.channels() == 3) {
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = bgr;
  }
  grey.convertTo(out, CV_32F);
  return out;
}

}  // namespace

bool TemplateFollower::Grab(const cv::Mat& image, const cv::Range& valid, const cv::Point& centre) {
  const int half = options_.template_px / 2;
  const cv::Rect box(centre.x - half, centre.y - half, options_.template_px, options_.template_px);
  if (box.x < 0 || box.x + box.width > image.cols || box.y < valid.start ||
      box.y + box.height > valid.end) {
    return false;
  }
  template_ = Grey(image(box));
  template_centre_ = centre;
  return true;
}

bool TemplateFollower::Start(const cv::Mat& image, const cv::Range& valid,
                             const Eigen::Vector2d& at_px) {
  if (!Grab(image, valid,
            cv::Point(static_cast<int>(std::lround(at_px.x())),
                      static_cast<int>(std::lround(at_px.y()))))) {
    return false;
  }
  cv::Scalar mean, sd;
  cv::meanStdDev(template_, mean, sd);
  if (sd[0] < options_.min_texture) return false;
  position_ = at_px;
  return true;
}

std::optional<Eigen::Vector2d> TemplateFollower::Follow(const cv::Mat& image,
                                                        const cv::Range& valid) {
  if (template_.empty()) return std::nullopt;
  const int half = options_.template_px / 2;
  const int cx = template_centre_.x, cy = template_centre_.y;
  // The point itself may lie between pixels: where it is from the template's centre.
  const Eigen::Vector2d offset = position_ - Eigen::Vector2d(cx, cy);
  const int reach = half + options_.search_px;
  const cv::Rect area = cv::Rect(cx - reach, cy - reach, 2 * reach + 1, 2 * reach + 1) &
                        cv::Rect(0, valid.start, image.cols, valid.size());
  if (area.width < options_.template_px + 2 || area.height < options_.template_px + 2)
    return std::nullopt;
  cv::Mat ssd;
  cv::matchTemplate(Grey(image(area)), template_, ssd, cv::TM_SQDIFF);
  double best;
  cv::Point at;
  cv::minMaxLoc(ssd, &best, nullptr, &at, nullptr);
  cv::Scalar mean, sd;
  cv::meanStdDev(template_, mean, sd);
  const double scale = sd[0] * sd[0] * template_.total();
  if (best > options_.max_relative_ssd * scale) return std::nullopt;
  // Eq. (4-10) in two dimensions: the vertex of the quadratic through the 3x3 SSD
  // neighbourhood. Two 1-D parabolas through the integer minimum miss the cross term, which
  // tilts one axis' estimate by the other's fraction on textures not aligned with the axes.
  double du = 0.0, dv = 0.0;
  if (at.x > 0 && at.x + 1 < ssd.cols && at.y > 0 && at.y + 1 < ssd.rows) {
    const auto s = [&](int dx, int dy) { return double(ssd.at<float>(at.y + dy, at.x + dx)); };
    const double gx = 0.5 * (s(1, 0) - s(-1, 0)), gy = 0.5 * (s(0, 1) - s(0, -1));
    const double hxx = s(1, 0) - 2 * s(0, 0) + s(-1, 0), hyy = s(0, 1) - 2 * s(0, 0) + s(0, -1);
    const double hxy = 0.25 * (s(1, 1) - s(1, -1) - s(-1, 1) + s(-1, -1));
    const double det = hxx * hyy - hxy * hxy;
    if (hxx > 0 && det > 0) {
      du = std::clamp(-(hyy * gx - hxy * gy) / det, -1.0, 1.0);
      dv = std::clamp(-(hxx * gy - hxy * gx) / det, -1.0, 1.0);
    }
  }
  const cv::Point centre(area.x + at.x + half, area.y + at.y + half);
  position_ = Eigen::Vector2d(centre.x + du, centre.y + dv) + offset;
  // Renewed around the point's own pixel, so that it stays on the point; the matched place
  // always fits.
  if (!Grab(image, valid,
            cv::Point(static_cast<int>(std::lround(position_.x())),
                      static_cast<int>(std::lround(position_.y()))))) {
    Grab(image, valid, centre);
  }
  return position_;
}

}  // namespace lookout
