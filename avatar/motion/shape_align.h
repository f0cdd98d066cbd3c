#pragma once
// Rigid head motion removal for 2D landmark shapes: the least-squares similarity transform
// (rotation, uniform scale, translation; Umeyama 1991) that maps chosen stable points of a shape
// onto a reference.
#include <span>

#include <Eigen/Core>

namespace likeness::motion {

// A shape is a 2 x P matrix of points (x, y columns).
using Shape2 = Eigen::Matrix2Xd;

struct Similarity2 {
  double scale = 1.0;
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();

  Shape2 apply(const Shape2& points) const {
    return (scale * rotation * points).colwise() + translation;
  }
};

// The similarity minimising sum |s R p_i + t - q_i|^2 over the listed point indices. Reflections
// are excluded. Throws likeness::Error when the points are degenerate (all coincident).
Similarity2 fit_similarity(const Shape2& from, const Shape2& to, std::span<const int> indices);

}  // namespace likeness::motion
