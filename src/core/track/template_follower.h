#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace lookout {

struct TemplateFollowerOptions {
  int template_px = 15;           // side of the square template, odd
  int search_px = 24;             // how far it may move between frames, each way
  double min_texture = 6.0;       // grey-level standard deviation a template needs
  double max_relative_ssd = 0.5;  // best SSD / (template variance x pixels), else lost
};

// Follows a picked point of the left image from frame to frame by SSD template search
// (ch. 3.4, the dissertation's manual tracking), with sub-pixel refinement by the vertex
// of the quadratic through the 3x3 SSD around the best place (Eq. 4-10 in two dimensions). The
// template is renewed at each found place, so it follows a ship's slowly changing aspect. Images
// are 8-bit BGR; only rows `valid` of them are read.
class TemplateFollower {
 public:
  explicit TemplateFollower(TemplateFollowerOptions options = {}) : options_(options) {}

  // False when the point is too near the valid rows' edge or has too little texture.
  bool Start(const cv::Mat& image, const cv::Range& valid, const Eigen::Vector2d& at_px);
  // The point in a new image, or nothing when it is lost (it moved out, or nothing matches).
  std::optional<Eigen::Vector2d> Follow(const cv::Mat& image, const cv::Range& valid);
  const Eigen::Vector2d& position() const { return position_; }

 private:
  bool Grab(const cv::Mat& image, const cv::Range& valid, const cv::Point& centre);

  TemplateFollowerOptions options_;
  cv::Mat template_;           // grey, float
  cv::Point template_centre_;  // pixel the template was cut around
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
};

}  // namespace lookout
