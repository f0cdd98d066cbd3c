#include "engine/warp_pass.h"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/mesh_pipeline.h"
#include "engine/rendering_begin.h"
#include "shaders/warp_frag.spv.h"
#include "shaders/warp_vert.spv.h"

namespace likeness::engine {
namespace {

struct WarpPush {
  uint32_t map_width, map_height;
};

}  // namespace

WarpPass::WarpPass(Context& context, Uploader& uploader, const WarpMapView& map, const Image& face_space)
    : context_(context), width_(map.width), height_(map.height) {
  if (map.width == 0 || map.height == 0 || map.uvm.size() != size_t(map.width) * map.height * 3)
    throw std::invalid_argument("warp map holds " + std::to_string(map.uvm.size()) + " floats for " +
                                std::to_string(map.width) + "x" + std::to_string(map.height) + " pixels (3 each)");
  const uint32_t max_side = context.limits().maxImageDimension2D;
  if (map.width > max_side || map.height > max_side)
    throw std::invalid_argument("warp map is " + std::to_string(map.width) + "x" + std::to_string(map.height) +
                                "; this device takes at most " + std::to_string(max_side) + " per side");
  map_ = uploader.make_buffer(std::as_bytes(map.uvm), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "warp_map");
  ImageDesc out{map.width, map.height, kColorFormat,
                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT};
  output_ = Image(context, out, "warp_output");
  sampler_ = make_linear_sampler(context, "warp_face_space_sampler");

  const std::array<VkDescriptorSetLayoutBinding, 2> bindings{{
      {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
  }};
  descriptors_ = make_single_descriptor_set(context, bindings, "warp");
  const VkDescriptorImageInfo image{sampler_, face_space.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkDescriptorBufferInfo buffer{map_.get(), 0, VK_WHOLE_SIZE};
  std::array<VkWriteDescriptorSet, 2> writes{};
  for (uint32_t i = 0; i < 2; ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = descriptors_.set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
  }
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[0].pImageInfo = &image;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  writes[1].pBufferInfo = &buffer;
  vkUpdateDescriptorSets(context.device(), 2, writes.data(), 0, nullptr);

  layout_ = make_pipeline_layout(context, descriptors_.layout, VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(WarpPush),
                                 "warp_pipeline_layout");
  const UniqueShaderModule vert = make_shader_module(context, likeness_spirv_warp_vert, "warp_vert");
  const UniqueShaderModule frag = make_shader_module(context, likeness_spirv_warp_frag, "warp_frag");
  const MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = layout_, .color_format = kColorFormat};
  pipeline_ = make_mesh_pipeline(context, desc, "warp_pipeline");
}

void WarpPass::record(VkCommandBuffer cmd) const {
  // Previous contents are discarded; the masks order this write after the last frame's copy out.
  transition_image(cmd, output_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                   VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  const VkExtent2D extent = output_.extent();
  // Not loaded: every pixel is written.
  begin_color_rendering(cmd, output_.view(), extent, {{0, 0}, extent}, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &descriptors_.set, 0, nullptr);
  const WarpPush push{width_, height_};
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

Pixels render_warp_offscreen(Context& context, const WarpMapView& map, const TextureView& face_space) {
  if (face_space.width == 0 || face_space.height == 0 ||
      face_space.rgba.size() != size_t(face_space.width) * face_space.height * 4)
    throw std::invalid_argument("face-space image is empty or its size does not match its pixels");
  Uploader uploader(context);
  const Image source = uploader.make_texture_rgba8(face_space.width, face_space.height, face_space.rgba, "warp_face_space");
  const WarpPass pass(context, uploader, map, source);
  FrameRing frames(context);
  OffscreenPresenter presenter(context, frames);
  FrameContext& frame = frames.begin();
  presenter.begin_frame(frame);
  pass.record(frame.cmd);
  presenter.record_handoff(frame, pass.output());
  frames.submit();
  presenter.end_frame(frame);
  return presenter.read(frame);
}

}  // namespace likeness::engine
