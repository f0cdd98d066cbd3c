#pragma once
// The avatar's frame: motion-model compute pass (modes + blink blend shape) -> eyeball pass
// (gaze) -> mouth-interior pass -> face pass, all in one rendering with a shared depth buffer
// inside the avatar's conservative screen rectangle -> composite over the photograph at the
// output's resolution. The photo, framed for the output, is rendered once per output size and
// copied in each frame; with MSAA the passes resolve into a face layer that is blended over it
// inside the rectangle, single-sampled they draw straight onto it. Recorded into one command
// buffer per frame; inputs are plain arrays, so engine/ stays free of the avatar's file formats.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "engine/composite_pass.h"
#include "engine/eyeball_pass.h"
#include "engine/face_bounds.h"
#include "engine/face_renderer.h"
#include "engine/fxaa_pass.h"
#include "engine/motion_model_data.h"
#include "engine/motion_pass.h"
#include "engine/mouth_pass.h"
#include "engine/photo_framing.h"
#include "engine/upload.h"

namespace likeness::engine {

class Context;
class FrameRing;

struct AvatarDesc {
  const MotionModelData* model = nullptr;  // the face surface and its fields (modes, then blink)
  FaceMeshData mesh;                       // uvs into face_texture, triangles (eyes and mouth cut open)
  TextureView face_texture;
  std::vector<EyeballDesc> eyes;           // usually two; none is allowed (eyes stay holes)
  MouthGeometry mouth;                     // may be empty (no interior)
  TextureView background;                  // the photo; empty: the border colour
  PhotoFraming framing;                    // where the photo lies in model space
  // After the composite, inside the face's rectangle (engine/fxaa_pass.h); None: the output as
  // rendered (the default, what every golden shows).
  PostAntiAliasing post_aa = PostAntiAliasing::None;
};

struct AvatarFrameInput {
  std::span<const float> mode_weights;   // alpha_k,t
  std::span<const float> blend_weights;  // blink etc.
  Gaze gaze;
  glm::vec4 light{0.3f, 0.4f, 1.0f, 0.0f};  // face shading as FaceFrameInput::light (w = 0: unlit)
};

class AvatarRenderer {
 public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D16_UNORM;

  // Throws std::invalid_argument for inconsistent inputs (mesh vs. model, textures, eyes, mouth,
  // framing, output size), naming what is wrong. settings.clear_color is the border colour.
  AvatarRenderer(Context& context, const AvatarDesc& desc, const RenderSettings& settings);

  // Records the whole frame into `cmd` (which must be submitted: the first frame after
  // construction or resize also renders the cached background). Leaves output() in
  // COLOR_ATTACHMENT_OPTIMAL, written at the COLOR_ATTACHMENT_OUTPUT stage (what
  // Presenter::record_handoff expects).
  void record(VkCommandBuffer cmd, const AvatarFrameInput& input) const;

  // New output size; the old targets are retired to `frames` (they may still be in flight).
  void resize(uint32_t width, uint32_t height, FrameRing& frames);

  // Face space, for the projector's warp pass (engine/warp_pass.h): the animated face drawn over
  // the rest surface's texture coordinates (shaders/warp_face_space.vert says how), into a
  // size x size target. The eyeballs (turned by the gaze) and the mouth interior are drawn there
  // too, before the face with the same depth test, so they show through the eye and mouth
  // openings; each through the affine map from model x, y to uv fitted to the rest face vertices
  // around it (avatar_renderer.cpp says why). Pixels nothing covers stay black. Call once before
  // record_face_space(); throws std::invalid_argument for a size the device cannot make.
  void create_face_space(uint32_t size);
  // Runs the motion pass and draws face space; leaves face_space() in SHADER_READ_ONLY_OPTIMAL,
  // written at COLOR_ATTACHMENT_OUTPUT (what WarpPass::record samples).
  void record_face_space(VkCommandBuffer cmd, const AvatarFrameInput& input) const;
  const Image& face_space() const { return face_space_; }

  const Image& output() const { return output_; }
  VkExtent2D extent() const { return output_.extent(); }
  VkSampleCountFlagBits samples() const { return samples_; }
  PostAntiAliasing post_aa() const { return post_aa_; }
  const MotionPass& motion() const { return motion_; }
  FrameCamera camera() const { return camera_; }
  // The pixel rectangle the MSAA passes cover for these weights (conservative: every face, eye
  // and mouth vertex lies inside it). Zero-sized when the avatar is off screen.
  VkRect2D layer_rect(std::span<const float> mode_weights, std::span<const float> blend_weights) const;

 private:
  void check_size(uint32_t width, uint32_t height) const;
  float motion_reach(std::span<const float> mode_weights, std::span<const float> blend_weights) const;
  // The eyes' and mouth's pixel rectangle (FxaaFeatures); zero-sized without eyes and mouth.
  VkRect2D features_rect(std::span<const float> mode_weights, std::span<const float> blend_weights) const;
  VkRect2D screen_rect(const glm::vec3& lo, const glm::vec3& hi) const;  // a model box's pixels, clipped
  void create_targets(uint32_t width, uint32_t height);
  void resize_post(uint32_t width, uint32_t height, FrameRing* frames);
  void create_face_pipeline();
  void record_face(VkCommandBuffer cmd, const AvatarFrameInput& input) const;
  // Everything up to the composite; returns the face's rectangle (zero-sized: off screen).
  VkRect2D record_composited(VkCommandBuffer cmd, const AvatarFrameInput& input) const;

  Context& context_;
  RenderSettings settings_;
  PhotoFraming framing_;
  VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
  Uploader uploader_;  // declared before the passes that upload through it
  MotionPass motion_;
  FaceBounds bounds_;
  EyeballPass eyes_;
  MouthPass mouth_;
  CompositePass composite_;
  PostAntiAliasing post_aa_ = PostAntiAliasing::None;
  std::optional<FxaaPass> fxaa_;  // built only when post_aa_ asks for it
  glm::vec3 extra_lo_{0.0f}, extra_hi_{0.0f};  // eyes and mouth, for layer_rect
  bool has_extra_ = false;
  Buffer uvs_, indices_;
  uint32_t index_count_ = 0;
  Image albedo_;
  UniqueSampler sampler_;
  FacePass face_;  // the face pipeline; its layout and albedo set also serve the face-space pipeline
  Image color_msaa_, depth_, layer_, output_;
  Image background_;                    // the framed photo at the output size
  std::vector<float> rest_lookup_;      // per vertex: rest x, y and d(u, v)/d(x, y) (face space)
  // Face space for what is off the face mesh: per eye, then the mouth, u and v as affine
  // functions of model x, y (u = m[0] x + m[1] y + m[2], v = m[3] x + m[4] y + m[5]).
  std::vector<std::array<double, 6>> eye_uv_maps_;
  std::array<double, 6> mouth_uv_map_{};
  glm::mat4 face_space_clip(const std::array<double, 6>& uv_map) const;
  Buffer rest_lookup_buffer_;
  UniquePipeline face_space_pipeline_;
  Image face_space_, face_space_depth_;
  mutable bool background_ready_ = false;  // rendered by the first frame after a (re)size
  FrameCamera camera_;
};

}  // namespace likeness::engine
