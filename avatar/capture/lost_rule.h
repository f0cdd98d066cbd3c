#pragma once
// Private to avatar_capture: the geometry and appearance checks behind FaceTracker's
// tracking-lost rule (the rule itself is documented in face_tracker.h).
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "avatar/capture/face_tracker.h"

namespace likeness::capture::detail {

struct Box {
  double left = 0, top = 0, right = 0, bottom = 0;
  double width() const { return right - left; }
  double height() const { return bottom - top; }
  double cx() const { return 0.5 * (left + right); }
  double cy() const { return 0.5 * (top + bottom); }
};

Box bounds(std::span<const float> xy);  // of the points x0 y0 x1 y1 ...

double fraction_outside(const Box& box, int width, int height);

// How a detector box sits relative to the landmarks predicted in it, in landmark-box units, so
// that a box derived from later landmarks matches what the shape predictor was trained on.
struct BoxRelation {
  double dx = 0, dy = 0, sx = 1, sy = 1;
  static BoxRelation between(const Box& detection, const Box& landmarks);
  Box apply(const Box& landmarks) const;
};

// The grey image inside box resampled to 24 x 24, zero mean, unit norm; all zeros when the patch
// is flat (a black or blank frame), so its similarity to anything is 0.
inline constexpr int kPatchSize = 24;
std::vector<float> face_patch(const cv::Mat& grey, const Box& box);

// Normalised cross-correlation of two face patches, -1..1.
float patch_similarity(const std::vector<float>& a, const std::vector<float>& b);

enum class LostCause { kNone, kJump, kSize, kOutside, kAppearance };
const char* to_string(LostCause cause);

// The rule for a shape predicted from the previous frame's landmarks: `now` its landmark box,
// `previous` the previous frame's, `reference` the one at the last detection, `similarity` of
// its face patch to the patch at the last detection.
LostCause check_followed_shape(const Box& now, const Box& previous, const Box& reference,
                               float similarity, int image_width, int image_height,
                               const TrackerOptions& options);

}  // namespace likeness::capture::detail
