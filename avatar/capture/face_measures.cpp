#include "avatar/capture/face_measures.h"

#include <cassert>
#include <cmath>

#include "avatar/capture/clip_track.h"

namespace likeness::capture {
namespace {

Point2 point(std::span<const float> xy, int index) {
  return {xy[size_t(2 * index)], xy[size_t(2 * index + 1)]};
}

Point2 mean_of(std::span<const float> xy, int first, int count) {
  Point2 sum;
  for (int i = first; i < first + count; ++i) {
    sum.x += xy[size_t(2 * i)];
    sum.y += xy[size_t(2 * i + 1)];
  }
  return {sum.x / float(count), sum.y / float(count)};
}

}  // namespace

Point2 right_eye_centre(std::span<const float> frame_xy) {
  assert(frame_xy.size() == size_t(2 * kPointCount));
  return mean_of(frame_xy, 36, 6);
}

Point2 left_eye_centre(std::span<const float> frame_xy) {
  assert(frame_xy.size() == size_t(2 * kPointCount));
  return mean_of(frame_xy, 42, 6);
}

float inter_ocular_distance(std::span<const float> frame_xy) {
  const Point2 r = right_eye_centre(frame_xy);
  const Point2 l = left_eye_centre(frame_xy);
  return std::hypot(l.x - r.x, l.y - r.y);
}

float inner_lip_opening(std::span<const float> frame_xy) {
  const Point2 r = right_eye_centre(frame_xy);
  const Point2 l = left_eye_centre(frame_xy);
  const float iod = std::hypot(l.x - r.x, l.y - r.y);
  if (!(iod > 0.0f)) return 0.0f;
  // Unit vector along the face's downward axis: the eye line rotated by +90 degrees (image y down).
  const float down_x = -(l.y - r.y) / iod;
  const float down_y = (l.x - r.x) / iod;
  constexpr int kPairs[3][2] = {{61, 67}, {62, 66}, {63, 65}};
  float sum = 0.0f;
  for (const auto& pair : kPairs) {
    const Point2 upper = point(frame_xy, pair[0]);
    const Point2 lower = point(frame_xy, pair[1]);
    sum += (lower.x - upper.x) * down_x + (lower.y - upper.y) * down_y;
  }
  return sum / 3.0f / iod;
}

}  // namespace likeness::capture
