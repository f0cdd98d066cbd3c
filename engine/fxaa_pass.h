#pragma once
// Post-process anti-aliasing (shaders/fxaa.frag: luma edges, blended along the edge) applied to
// the avatar's output after the composite, inside a pixel rectangle only (the face's: the photo
// around it is smooth already, and a full-frame pass is what a CPU rasteriser can least afford).
// An alternative to MSAA where MSAA costs per sample; on lavapipe it is not cheaper over the
// photo avatar's full-height rectangle (docs/performance.md, "Anti-aliasing at 1080p").
#include <cstdint>

#include "engine/handles.h"
#include "engine/pipeline.h"
#include "engine/resources.h"

namespace likeness::engine {

class Context;
class FrameRing;

// How the avatar's edges are smoothed after rendering (MSAA is chosen separately, by samples).
// Fxaa: over the face's whole rectangle. FxaaFeatures: over the eyes' and mouth's rectangle only,
// for the photo avatar, whose mesh covers the whole photo so that its only geometric edges are
// the eye openings and the mouth (a silhouette against another background stays hard).
enum class PostAntiAliasing { None, Fxaa, FxaaFeatures };

class FxaaPass {
 public:
  // Texels read beyond the rectangle on each side (the shader's edge walk and its neighbours).
  static constexpr uint32_t kMargin = 10;

  FxaaPass(Context& context, VkFormat color_format);

  // The scratch copy for targets of this size; the old one is retired to `frames` when given.
  void resize(uint32_t width, uint32_t height, FrameRing* frames);

  // `target` (resize()'s size, TRANSFER_SRC usage) in COLOR_ATTACHMENT_OPTIMAL, written at
  // COLOR_ATTACHMENT_OUTPUT: copies the rectangle plus kMargin aside and rewrites the rectangle
  // anti-aliased. Leaves `target` in the same layout, written at COLOR_ATTACHMENT_OUTPUT.
  void record(VkCommandBuffer cmd, const Image& target, const VkRect2D& area) const;

 private:
  Context& context_;
  UniqueSampler sampler_;
  SingleDescriptorSet descriptors_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;
  Image scratch_;
};

}  // namespace likeness::engine
