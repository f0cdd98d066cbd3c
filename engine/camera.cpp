#include "engine/camera.h"

#include <algorithm>

namespace likeness::engine {

glm::mat4 fit_front_orthographic(const glm::vec3& lo, const glm::vec3& hi, float aspect, float margin) {
  const glm::vec3 centre = 0.5f * (lo + hi);
  const glm::vec3 size = hi - lo;
  // Half extents that contain the box in both directions at this aspect ratio.
  float half_h = 0.5f * std::max(size.y, size.x / aspect) * (1.0f + 2.0f * margin);
  float half_w = half_h * aspect;
  const float depth = std::max(size.z, 1e-6f) * 1.5f;  // slack so deformed vertices stay inside
  glm::mat4 m(1.0f);
  m[0][0] = 1.0f / half_w;
  m[1][1] = -1.0f / half_h;                 // Vulkan clip space: +y is down on screen
  m[2][2] = -1.0f / (2.0f * depth);         // z = centre + depth -> 0, centre - depth -> 1
  m[3][0] = -centre.x / half_w;
  m[3][1] = centre.y / half_h;
  m[3][2] = 0.5f + centre.z / (2.0f * depth);
  return m;
}

}  // namespace likeness::engine
