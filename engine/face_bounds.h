#pragma once
// A conservative screen rectangle of the deformed face, computed on the CPU without reading the
// GPU's deformed positions: the undeformed box grown by sum_f |w_f| * max_v |psi_f(v)|. The MSAA
// face pass renders (clears, rasterises, resolves) only inside it, which on a CPU rasteriser
// (lavapipe) is most of the frame's cost.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vulkan/vulkan.h>

#include "engine/motion_model_data.h"

namespace likeness::engine {

class FaceBounds {
 public:
  explicit FaceBounds(const MotionModelData& model);

  // Pixel rectangle (inside `extent`) that contains every deformed vertex for these weights,
  // plus `margin_px` for MSAA edges. Zero-sized when the face is entirely off screen.
  VkRect2D screen_rect(const glm::mat4& clip_from_model, VkExtent2D extent, std::span<const float> mode_weights,
                       std::span<const float> blend_weights, int margin_px = 2) const;

  const glm::vec3& lo() const { return lo_; }
  const glm::vec3& hi() const { return hi_; }
  float max_field_length(uint32_t field) const { return max_length_[field]; }

 private:
  glm::vec3 lo_{0.0f}, hi_{0.0f};
  uint32_t mode_count_ = 0;
  std::vector<float> max_length_;  // per field, max over vertices of |psi_f(v)|
};

}  // namespace likeness::engine
