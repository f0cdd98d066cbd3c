#pragma once
// The composite, in two parts. record_background(): a full-screen triangle that samples the
// photograph through the face camera's framing (engine/photo_framing.h) at the output's
// resolution; the renderer does it once per output size and caches the result, because on a CPU
// rasteriser a full-frame textured pass costs more than the rest of the frame. record_over():
// inside the face's rectangle only, the resolved face layer (premultiplied by its MSAA coverage)
// blended over the output that already holds that background.
#include <cstdint>
#include <span>

#include <glm/vec4.hpp>

#include "engine/handles.h"
#include "engine/pipeline.h"
#include "engine/resources.h"
#include "shared/avatar_params.h"

namespace likeness::engine {

class Context;
class FrameRing;
class Uploader;

class CompositePass {
 public:
  // An empty photo (0x0) composites over the border colour alone. Throws std::invalid_argument
  // for a photo whose byte count does not match its size or that exceeds the device's limit.
  CompositePass(Context& context, Uploader& uploader, uint32_t photo_width, uint32_t photo_height,
                std::span<const uint8_t> photo_rgba, VkFormat color_format);

  // Points the pass at the face layer (a sampled image of the output's size). When a previous
  // layer was bound, its descriptors are retired to `frames` (a frame in flight may use them).
  void bind_layer(const Image& layer, FrameRing* frames);

  // Inside an active single-sample rendering covering the output: photo (or border) everywhere.
  void record_background(VkCommandBuffer cmd, const glm::vec4& photo_uv_from_ndc, const glm::vec4& border) const;
  // Inside an active single-sample rendering (colour loaded) whose scissor is the layer's
  // rendered rectangle; the layer must be in SHADER_READ_ONLY_OPTIMAL.
  void record_over(VkCommandBuffer cmd) const;

  bool has_photo() const { return has_photo_; }

 private:
  Context& context_;
  bool has_photo_ = false;
  Image photo_;
  UniqueSampler sampler_;
  SingleDescriptorSet descriptors_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_, over_pipeline_;
};

}  // namespace likeness::engine
