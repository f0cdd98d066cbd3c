#pragma once
// The mouth-interior pass (the paper has none): a dark cavity, upper teeth fixed to the head and
// lower teeth that follow the jaw, drawn after the eyeballs and before the face with depth test
// and write on, so they show only where the lips part.
//
// How the lower teeth follow the jaw: every mouth vertex names one face vertex (its anchor) and
// a weight, and moves by weight * (deformed[anchor] - base[anchor]). The vertex shader reads the
// motion-model compute output directly (the same buffer the face pass draws), so the teeth move
// with exactly the deformation the face shows, at no CPU cost and with no readback. Weight 0
// fixes a vertex to the head (upper teeth, the back of the cavity); weight 1 at a chin or
// lower-lip anchor carries it with the jaw; weights in between stretch the cavity.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/handles.h"
#include "engine/motion_model_data.h"
#include "engine/pipeline.h"
#include "engine/resources.h"

namespace likeness::engine {

class Context;
class Uploader;

struct MouthVertex {
  glm::vec3 position{0.0f};  // rest position, model space
  uint32_t anchor = 0;       // face vertex that carries it
  float weight = 0.0f;       // how much of the anchor's displacement it takes
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};  // linear 0..1 (unlit; alpha ignored)
};

// Cavity and teeth in one triangle list (they share a pipeline; colour is per vertex).
struct MouthGeometry {
  std::vector<MouthVertex> vertices;
  std::vector<uint32_t> indices;  // 3 per triangle

  bool empty() const { return indices.empty(); }
};

class MouthPass {
 public:
  // `deformed_positions` is MotionPass::deformed_positions() of `model` (vec4 per vertex).
  // Throws std::invalid_argument naming the bad vertex or index (anchor out of range,
  // non-finite values, index out of range, index count not a multiple of 3).
  MouthPass(Context& context, Uploader& uploader, const MouthGeometry& geometry, const MotionModelData& model,
            VkBuffer deformed_positions, VkSampleCountFlagBits samples, VkFormat color_format,
            VkFormat depth_format);

  // Inside an active rendering; the deformed positions must be visible to vertex shaders.
  void record(VkCommandBuffer cmd, const glm::mat4& clip_from_model) const;

  // Face space (engine::AvatarRenderer::record_face_space): into a single-sampled target, whatever
  // the sample count above. Call create_face_space_pipeline() once first.
  void create_face_space_pipeline();
  void record_face_space(VkCommandBuffer cmd, const glm::mat4& clip_from_model) const;

  bool empty() const { return index_count_ == 0; }
  // Model-space bounds of the rest positions and the largest |weight| (for screen bounds).
  glm::vec3 lo() const { return lo_; }
  glm::vec3 hi() const { return hi_; }
  float max_weight() const { return max_weight_; }

 private:
  UniquePipeline make_pipeline(VkSampleCountFlagBits samples) const;
  void draw(VkCommandBuffer cmd, VkPipeline pipeline, const glm::mat4& clip_from_model) const;

  Context& context_;
  VkSampleCountFlagBits samples_;
  VkFormat color_format_, depth_format_;
  Buffer vertices_, indices_;
  uint32_t index_count_ = 0;
  glm::vec3 lo_{0.0f}, hi_{0.0f};
  float max_weight_ = 0.0f;
  SingleDescriptorSet descriptors_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;
  UniquePipeline face_space_pipeline_;  // only when samples_ is not 1 (else pipeline_ serves)
};

}  // namespace likeness::engine
