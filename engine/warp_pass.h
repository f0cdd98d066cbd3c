#pragma once
// The projector warp pass: samples a face-space image (the avatar in its texture coordinates)
// through a baked warp map into the projector's image. The map holds, per projector pixel, the
// texture coordinate (u, v) its light lands on and a mask (1 on the surface, 0 off it); it comes
// from calib/ (calib::bake_warp_map) and lives in a storage buffer, read by pixel index.
#include <cstdint>
#include <span>

#include "engine/face_renderer.h"
#include "engine/handles.h"
#include "engine/offscreen_presenter.h"
#include "engine/pipeline.h"
#include "engine/resources.h"
#include "engine/upload.h"

namespace likeness::engine {

class Context;

struct WarpMapView {
  uint32_t width = 0, height = 0;
  std::span<const float> uvm;  // 3 floats per pixel, rows top-down
};

class WarpPass {
 public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

  // `face_space` must stay alive and be in SHADER_READ_ONLY_OPTIMAL when record() runs.
  // Throws std::invalid_argument for a map whose size does not match its data or the device.
  WarpPass(Context& context, Uploader& uploader, const WarpMapView& map, const Image& face_space);

  // Leaves output() in COLOR_ATTACHMENT_OPTIMAL, written at COLOR_ATTACHMENT_OUTPUT.
  void record(VkCommandBuffer cmd) const;

  const Image& output() const { return output_; }
  VkExtent2D extent() const { return output_.extent(); }

 private:
  Context& context_;
  uint32_t width_ = 0, height_ = 0;
  Buffer map_;
  Image output_;
  UniqueSampler sampler_;
  SingleDescriptorSet descriptors_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;
};

// One warped frame offscreen: uploads `face_space`, runs the pass and reads the projector image
// back (verify pictures, tests). Throws std::invalid_argument like the constructor.
Pixels render_warp_offscreen(Context& context, const WarpMapView& map, const TextureView& face_space);

}  // namespace likeness::engine
