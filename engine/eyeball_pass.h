#pragma once
// The eyeball pass: one UV sphere per eye, each with its own texture, placed in face (model)
// space behind the eye openings of the face mesh and turned by the gaze. Drawn before the face
// with depth test and write on, so the face drawn after it hides every part of the sphere except
// what shows through the openings (the face mesh has its eyes cut out).
//
// Texture mapping: the texture is the eye as seen from the front, i.e. the orthographic
// projection of the sphere's front hemisphere onto its disc: texel (u, v) = (0.5, 0.5) + 0.5 *
// (x, -y) / radius, v from the top. That is what an eye region cut from a frontal photograph
// is. The back hemisphere takes the texture's rim (the sclera colour).
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/handles.h"
#include "engine/pipeline.h"
#include "engine/resources.h"

namespace likeness::engine {

class Context;
class Uploader;
struct TextureView;

struct EyeballDesc {
  glm::vec3 centre{0.0f};  // model space
  float radius = 1.0f;     // model units
  uint32_t texture_width = 0, texture_height = 0;
  std::span<const uint8_t> texture_rgba;  // rows top-down
};

struct Gaze {
  float yaw_degrees = 0.0f;    // > 0: toward +x (the image's right, the avatar's left)
  float pitch_degrees = 0.0f;  // > 0: up (+y)
};

// The eye-to-model matrix: translate(centre) * gaze rotation * scale(radius). The rotation
// turns the sphere's pole (+z, the pupil) toward (sin yaw cos pitch, sin pitch, cos yaw cos pitch).
glm::mat4 eye_from_gaze(const glm::vec3& centre, float radius, const Gaze& gaze);

class EyeballPass {
 public:
  static constexpr uint32_t kRings = 32, kSegments = 48;  // tessellation of the unit sphere

  // Throws std::invalid_argument for a bad radius, a non-finite centre or an empty texture.
  EyeballPass(Context& context, Uploader& uploader, std::span<const EyeballDesc> eyes,
              VkSampleCountFlagBits samples, VkFormat color_format, VkFormat depth_format);

  // Inside an active rendering with the formats above; viewport and scissor already set.
  void record(VkCommandBuffer cmd, const glm::mat4& clip_from_model, const Gaze& gaze) const;

  // Face space (engine::AvatarRenderer::record_face_space): a single-sampled target, whatever the
  // sample count above, and one clip-from-model matrix per eye (each eye has its own local map
  // from model x, y to the rest surface's uv). Call create_face_space_pipeline() once first.
  void create_face_space_pipeline();
  void record_face_space(VkCommandBuffer cmd, std::span<const glm::mat4> clip_from_model_per_eye,
                         const Gaze& gaze) const;

  size_t eye_count() const { return eyes_.size(); }
  // Model-space bounds of the spheres (whatever the gaze); empty when there are no eyes.
  glm::vec3 lo() const { return lo_; }
  glm::vec3 hi() const { return hi_; }
  glm::vec3 centre(size_t eye) const { return eyes_.at(eye).centre; }
  float radius(size_t eye) const { return eyes_.at(eye).radius; }

 private:
  UniquePipeline make_pipeline(VkSampleCountFlagBits samples) const;
  // One matrix per eye, or a single one for all of them.
  void draw(VkCommandBuffer cmd, VkPipeline pipeline, std::span<const glm::mat4> clip_from_model_per_eye,
            const Gaze& gaze) const;

  struct Eye {
    glm::vec3 centre;
    float radius;
    Image texture;
    SingleDescriptorSet descriptors;
  };
  Context& context_;
  std::vector<Eye> eyes_;
  glm::vec3 lo_{0.0f}, hi_{0.0f};
  Buffer vertices_, indices_;
  uint32_t index_count_ = 0;
  UniqueSampler sampler_;
  UniquePipelineLayout layout_;
  VkSampleCountFlagBits samples_;
  VkFormat color_format_, depth_format_;
  UniquePipeline pipeline_;
  UniquePipeline face_space_pipeline_;  // only when samples_ is not 1 (else pipeline_ serves)
};

}  // namespace likeness::engine
