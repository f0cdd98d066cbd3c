#pragma once
// The avatar's camera, derived from the photograph: the photo occupies a rectangle of model
// space (the face mesh is fitted in the photo's own frame), and the output, whatever its size,
// shows that rectangle letterboxed (Contain) or cropped (Cover) by a front orthographic camera.
// The composite samples the photo through the same mapping, so face and photo always line up
// and the output resolution is independent of the photo's.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <vulkan/vulkan.h>

namespace likeness::engine {

enum class PhotoFit {
  Contain,  // all of the photo visible, bars (the border colour) on two sides
  Cover,    // the output filled, the photo cropped on two sides
};

struct PhotoFraming {
  glm::vec2 lo{-1.0f}, hi{1.0f};  // model xy of the photo's bottom-left and top-right corners
  float z_lo = -1.0f, z_hi = 1.0f;  // model z range to keep inside the depth range (larger z is nearer)
  PhotoFit fit = PhotoFit::Contain;
};

struct FrameCamera {
  glm::mat4 clip_from_model{1.0f};  // Vulkan clip space: +y down, depth 0 (near) .. 1
  glm::vec4 photo_uv_from_ndc{0.0f};  // uv = ndc.xy * xy + zw, v from the top of the photo
};

// Throws std::invalid_argument for an empty or non-finite rectangle or z range.
FrameCamera frame_camera(const PhotoFraming& framing, VkExtent2D extent);

}  // namespace likeness::engine
