#include "engine/face_bounds.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace likeness::engine {

FaceBounds::FaceBounds(const MotionModelData& model) : mode_count_(model.mode_count) {
  const auto* p = model.base_xyz.data();
  lo_ = hi_ = glm::vec3(p[0], p[1], p[2]);
  for (uint32_t v = 0; v < model.vertex_count; ++v) {
    const glm::vec3 q(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
    lo_ = glm::min(lo_, q);
    hi_ = glm::max(hi_, q);
  }
  max_length_.assign(model.field_count(), 0.0f);
  for (uint32_t f = 0; f < model.field_count(); ++f) {
    const float* d = &model.fields_xyz[size_t(f) * model.vertex_count * 3];
    for (uint32_t v = 0; v < model.vertex_count; ++v)
      max_length_[f] = std::max(max_length_[f], glm::length(glm::vec3(d[3 * v], d[3 * v + 1], d[3 * v + 2])));
  }
}

VkRect2D FaceBounds::screen_rect(const glm::mat4& clip_from_model, VkExtent2D extent,
                                 std::span<const float> mode_weights, std::span<const float> blend_weights,
                                 int margin_px) const {
  float grow = 0.0f;
  for (size_t k = 0; k < mode_weights.size() && k < mode_count_; ++k) grow += std::abs(mode_weights[k]) * max_length_[k];
  for (size_t b = 0; b < blend_weights.size() && mode_count_ + b < max_length_.size(); ++b)
    grow += std::abs(blend_weights[b]) * max_length_[mode_count_ + b];
  const glm::vec3 lo = lo_ - glm::vec3(grow), hi = hi_ + glm::vec3(grow);

  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
    const glm::vec4 clip = clip_from_model * glm::vec4(p, 1.0f);
    if (clip.w <= 0.0f) return {{0, 0}, extent};  // behind the eye: no safe bound, take it all
    const float sx = (clip.x / clip.w * 0.5f + 0.5f) * float(extent.width);
    const float sy = (clip.y / clip.w * 0.5f + 0.5f) * float(extent.height);
    x0 = std::min(x0, sx), x1 = std::max(x1, sx), y0 = std::min(y0, sy), y1 = std::max(y1, sy);
  }
  const auto clamp_to = [](float v, uint32_t size) {
    return static_cast<int32_t>(std::clamp(v, 0.0f, float(size)));
  };
  const int32_t left = clamp_to(std::floor(x0) - float(margin_px), extent.width);
  const int32_t top = clamp_to(std::floor(y0) - float(margin_px), extent.height);
  const int32_t right = clamp_to(std::ceil(x1) + float(margin_px), extent.width);
  const int32_t bottom = clamp_to(std::ceil(y1) + float(margin_px), extent.height);
  if (right <= left || bottom <= top) return {{0, 0}, {0, 0}};
  return {{left, top}, {uint32_t(right - left), uint32_t(bottom - top)}};
}

}  // namespace likeness::engine
