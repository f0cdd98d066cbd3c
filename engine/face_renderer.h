#pragma once
// The face renderer: motion-model compute pass, then the face pass (deformed mesh, textured,
// depth-tested, MSAA) into colour and depth targets it owns, resolved to a single-sample image
// that a Presenter hands to a window or reads back.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "engine/face_bounds.h"
#include "engine/handles.h"
#include "engine/mesh_pipeline.h"
#include "engine/motion_model_data.h"
#include "engine/motion_pass.h"
#include "engine/resources.h"
#include "engine/upload.h"

namespace likeness::engine {

class Context;
class FrameRing;

struct FaceMeshData {
  std::vector<float> uvs;         // 2 per vertex, v from the top of the texture
  std::vector<uint32_t> indices;  // 3 per triangle
};

struct TextureView {
  uint32_t width = 0, height = 0;
  std::span<const uint8_t> rgba;  // rows top-down
};

// The checks both face renderers make before uploading (std::invalid_argument naming the
// cause): uvs one per vertex, whole triangles, indices in range; a texture that is not empty,
// fits the device (`max_side`) and holds width * height RGBA pixels. `what` names the texture.
void validate_face_mesh(const FaceMeshData& mesh, const MotionModelData& model);
void validate_texture(const TextureView& texture, uint32_t max_side, const std::string& what);

struct RenderSettings {
  uint32_t width = 1024, height = 1024;
  uint32_t samples = 4;  // clamped to what the device supports
  glm::vec4 clear_color{0.08f, 0.08f, 0.10f, 1.0f};
};

struct FaceFrameInput {
  std::span<const float> mode_weights;   // alpha_k,t
  std::span<const float> blend_weights;  // blink etc.
  glm::mat4 clip_from_model{1.0f};
  glm::vec4 light{0.3f, 0.4f, 1.0f, 0.0f};  // xyz towards the light, w = shading amount
};

class FaceRenderer {
 public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D16_UNORM;

  // Throws std::invalid_argument for inconsistent mesh data (index out of range, uv count).
  FaceRenderer(Context& context, const MotionModelData& model, const FaceMeshData& mesh,
               const TextureView& texture, const RenderSettings& settings);

  // Records the whole frame. Leaves output() in COLOR_ATTACHMENT_OPTIMAL, written at the
  // COLOR_ATTACHMENT_OUTPUT stage.
  void record(VkCommandBuffer cmd, const FaceFrameInput& input) const;

  // New target size; the old targets are retired to `frames` (they may still be in flight).
  void resize(uint32_t width, uint32_t height, FrameRing& frames);

  const Image& output() const { return resolved_; }
  const MotionPass& motion() const { return motion_; }
  const FaceBounds& bounds() const { return bounds_; }
  VkSampleCountFlagBits samples() const { return samples_; }
  VkExtent2D extent() const { return resolved_.extent(); }

 private:
  void create_targets(uint32_t width, uint32_t height);
  void clear_output(VkCommandBuffer cmd) const;

  Context& context_;
  RenderSettings settings_;
  VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
  Uploader uploader_;  // declared before the passes that upload through it
  MotionPass motion_;
  FaceBounds bounds_;
  Buffer uvs_, indices_;
  uint32_t index_count_ = 0;
  Image albedo_;
  UniqueSampler sampler_;
  Image color_msaa_, depth_, resolved_;
  FacePass pass_;
};

}  // namespace likeness::engine
