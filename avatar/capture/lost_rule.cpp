#include "avatar/capture/lost_rule.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace likeness::capture::detail {

Box bounds(std::span<const float> xy) {
  Box box{1e30, 1e30, -1e30, -1e30};
  for (size_t i = 0; i + 1 < xy.size(); i += 2) {
    box.left = std::min(box.left, double(xy[i]));
    box.top = std::min(box.top, double(xy[i + 1]));
    box.right = std::max(box.right, double(xy[i]));
    box.bottom = std::max(box.bottom, double(xy[i + 1]));
  }
  return box;
}

double fraction_outside(const Box& box, int width, int height) {
  const double area = std::max(box.width(), 1.0) * std::max(box.height(), 1.0);
  const double iw = std::max(0.0, std::min(box.right, double(width)) - std::max(box.left, 0.0));
  const double ih = std::max(0.0, std::min(box.bottom, double(height)) - std::max(box.top, 0.0));
  return 1.0 - std::min(1.0, iw * ih / area);
}

BoxRelation BoxRelation::between(const Box& detection, const Box& landmarks) {
  const double w = std::max(landmarks.width(), 1.0);
  const double h = std::max(landmarks.height(), 1.0);
  return {(detection.cx() - landmarks.cx()) / w, (detection.cy() - landmarks.cy()) / h,
          detection.width() / w, detection.height() / h};
}

Box BoxRelation::apply(const Box& landmarks) const {
  const double cx = landmarks.cx() + dx * landmarks.width();
  const double cy = landmarks.cy() + dy * landmarks.height();
  const double hw = 0.5 * sx * landmarks.width();
  const double hh = 0.5 * sy * landmarks.height();
  return {cx - hw, cy - hh, cx + hw, cy + hh};
}

std::vector<float> face_patch(const cv::Mat& grey, const Box& box) {
  std::vector<float> values(size_t(kPatchSize) * kPatchSize, 0.0f);
  const int left = std::clamp(int(std::lround(box.left)), 0, grey.cols);
  const int top = std::clamp(int(std::lround(box.top)), 0, grey.rows);
  const int right = std::clamp(int(std::lround(box.right)), 0, grey.cols);
  const int bottom = std::clamp(int(std::lround(box.bottom)), 0, grey.rows);
  if (right - left < 2 || bottom - top < 2) return values;
  cv::Mat patch;
  cv::resize(grey(cv::Rect(left, top, right - left, bottom - top)), patch,
             cv::Size(kPatchSize, kPatchSize), 0, 0, cv::INTER_AREA);
  double sum = 0;
  for (int y = 0; y < kPatchSize; ++y)
    for (int x = 0; x < kPatchSize; ++x) {
      const float v = patch.at<unsigned char>(y, x);
      values[size_t(y * kPatchSize + x)] = v;
      sum += v;
    }
  const float mean = float(sum / double(values.size()));
  double norm = 0;
  for (float& v : values) {
    v -= mean;
    norm += double(v) * v;
  }
  // Below about one grey level of standard deviation the patch is flat: no face to compare.
  if (norm < double(values.size())) {
    std::fill(values.begin(), values.end(), 0.0f);
    return values;
  }
  const float scale = float(1.0 / std::sqrt(norm));
  for (float& v : values) v *= scale;
  return values;
}

float patch_similarity(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return 0.0f;
  double dot = 0;
  for (size_t i = 0; i < a.size(); ++i) dot += double(a[i]) * b[i];
  return float(dot);
}

const char* to_string(LostCause cause) {
  switch (cause) {
    case LostCause::kNone: return "none";
    case LostCause::kJump: return "jump";
    case LostCause::kSize: return "size";
    case LostCause::kOutside: return "outside";
    case LostCause::kAppearance: return "appearance";
  }
  return "unknown";
}

LostCause check_followed_shape(const Box& now, const Box& previous, const Box& reference,
                               float similarity, int image_width, int image_height,
                               const TrackerOptions& options) {
  const double reference_width = std::max(reference.width(), 1.0);
  const double jump = std::hypot(now.cx() - previous.cx(), now.cy() - previous.cy());
  if (jump > options.max_jump * reference_width) return LostCause::kJump;
  const double rw = now.width() / reference_width;
  const double rh = now.height() / std::max(reference.height(), 1.0);
  if (rw < options.min_size_ratio || rw > options.max_size_ratio || rh < options.min_size_ratio ||
      rh > options.max_size_ratio)
    return LostCause::kSize;
  if (fraction_outside(now, image_width, image_height) > options.max_outside)
    return LostCause::kOutside;
  if (similarity < options.min_similarity) return LostCause::kAppearance;
  return LostCause::kNone;
}

}  // namespace likeness::capture::detail
