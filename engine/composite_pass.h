#pragma once
// The composite: a full-screen triangle that puts the resolved face layer (premultiplied by its
// MSAA coverage) over the photograph, sampled through the face camera's framing
// (engine/photo_framing.h). Single-sampled and cheap: one texture fetch of the photo per pixel,
// one of the layer inside the face's rectangle.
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

  // Inside an active single-sample rendering covering the output. The layer must be in
  // SHADER_READ_ONLY_OPTIMAL.
  void record(VkCommandBuffer cmd, const gpu::CompositeParams& params) const;

  bool has_photo() const { return has_photo_; }

 private:
  Context& context_;
  bool has_photo_ = false;
  Image photo_;
  UniqueSampler sampler_;
  SingleDescriptorSet descriptors_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;
};

}  // namespace likeness::engine
