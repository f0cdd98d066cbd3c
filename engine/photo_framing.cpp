#include "engine/photo_framing.h"

#include <cmath>
#include <stdexcept>

namespace likeness::engine {

FrameCamera frame_camera(const PhotoFraming& f, VkExtent2D extent) {
  const float width = f.hi.x - f.lo.x, height = f.hi.y - f.lo.y;
  if (!(std::isfinite(width) && std::isfinite(height) && width > 0.0f && height > 0.0f))
    throw std::invalid_argument("the photo's rectangle in model space is empty or not finite");
  if (!(std::isfinite(f.z_lo) && std::isfinite(f.z_hi) && f.z_hi > f.z_lo))
    throw std::invalid_argument("the avatar's depth range is empty or not finite");
  if (extent.width == 0 || extent.height == 0) throw std::invalid_argument("the output size is zero");
  const float photo_aspect = width / height;
  const float output_aspect = float(extent.width) / float(extent.height);
  // Contain: the photo's limiting side fills the output; Cover: the other side does.
  const bool output_wider = output_aspect > photo_aspect;
  const bool height_limits = (f.fit == PhotoFit::Contain) == output_wider;
  const float half_h = height_limits ? 0.5f * height : 0.5f * width / output_aspect;
  const float half_w = half_h * output_aspect;
  const glm::vec2 centre = 0.5f * (f.lo + f.hi);
  // Half the depth range again on each side, so deformed vertices stay inside.
  const float slack = 0.5f * (f.z_hi - f.z_lo);
  const float near = f.z_hi + slack, far = f.z_lo - slack;

  FrameCamera camera;
  glm::mat4& m = camera.clip_from_model;
  m = glm::mat4(1.0f);
  m[0][0] = 1.0f / half_w;
  m[1][1] = -1.0f / half_h;  // model +y is up on screen, clip +y is down
  m[2][2] = -1.0f / (near - far);
  m[3][0] = -centre.x / half_w;
  m[3][1] = centre.y / half_h;
  m[3][2] = near / (near - far);
  camera.photo_uv_from_ndc = {half_w / width, half_h / height, 0.5f, 0.5f};
  return camera;
}

}  // namespace likeness::engine
