#include "engine/fxaa_pass.h"

#include <algorithm>
#include <array>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/image_transfers.h"
#include "engine/mesh_pipeline.h"
#include "engine/rendering_begin.h"
#include "engine/vk_check.h"
#include "shaders/composite_vert.spv.h"
#include "shaders/fxaa_frag.spv.h"

namespace likeness::engine {

namespace {

const std::array<VkDescriptorSetLayoutBinding, 1> kBindings{{
    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
}};

struct FxaaPush {  // shaders/fxaa.frag's push block
  float valid[4];
  float inv_size[2];
};

}  // namespace

FxaaPass::FxaaPass(Context& context, VkFormat color_format) : context_(context) {
  // Linear: the blend across the edge is a bilinear read between the pixel and its neighbour.
  sampler_ = make_linear_sampler(context, "fxaa_sampler");
  descriptors_ = make_single_descriptor_set(context, kBindings, "fxaa");
  layout_ = make_pipeline_layout(context, descriptors_.layout, VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(FxaaPush),
                                 "fxaa_pipeline_layout");
  const UniqueShaderModule vert = make_shader_module(context, likeness_spirv_composite_vert, "fxaa_vert");
  const UniqueShaderModule frag = make_shader_module(context, likeness_spirv_fxaa_frag, "fxaa_frag");
  const MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = layout_, .color_format = color_format};
  pipeline_ = make_mesh_pipeline(context, desc, "fxaa_pipeline");
}

void FxaaPass::resize(uint32_t width, uint32_t height, FrameRing* frames) {
  if (frames) {
    frames->retire(std::move(scratch_));
    frames->retire(std::move(descriptors_));
  }
  scratch_ = Image(context_,
                   {width, height, VK_FORMAT_R8G8B8A8_UNORM,
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_SAMPLE_COUNT_1_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT},
                   "fxaa_scratch");
  // A set that a pending frame uses must not be updated: a fresh one per scratch image.
  descriptors_ = make_single_descriptor_set(context_, kBindings, "fxaa");
  write_sampled_image(context_, descriptors_.set, 0, sampler_, scratch_.view());
}

void FxaaPass::record(VkCommandBuffer cmd, const Image& target, const VkRect2D& area) const {
  const VkExtent2D size = scratch_.extent();
  if (area.extent.width == 0 || area.extent.height == 0 || size.width == 0) return;
  // The copy: the rectangle grown by the margin, clipped to the image.
  const auto grow_lo = [](int32_t v) { return uint32_t(std::max<int64_t>(0, int64_t(v) - kMargin)); };
  const uint32_t x0 = grow_lo(area.offset.x), y0 = grow_lo(area.offset.y);
  const uint32_t x1 = std::min(size.width, uint32_t(area.offset.x) + area.extent.width + kMargin);
  const uint32_t y1 = std::min(size.height, uint32_t(area.offset.y) + area.extent.height + kMargin);

  const VkPipelineStageFlags2 color_out = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkAccessFlags2 color_write = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  const VkPipelineStageFlags2 copy_stage = VK_PIPELINE_STAGE_2_COPY_BIT;
  transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, color_out, color_write, copy_stage,
                   VK_ACCESS_2_TRANSFER_READ_BIT);
  // Discarded (UNDEFINED): only the copied rectangle is read; the source stage orders this after
  // the previous frame's reads of the scratch.
  transition_image(cmd, scratch_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                   copy_stage, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  copy_image_rect(cmd, target, scratch_, {{int32_t(x0), int32_t(y0)}, {x1 - x0, y1 - y0}});
  transition_image(cmd, scratch_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, copy_stage, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, copy_stage, VK_ACCESS_2_NONE, color_out, color_write);

  begin_color_rendering(cmd, target.view(), size, area, VK_ATTACHMENT_LOAD_OP_LOAD);
  const FxaaPush push{{float(x0), float(y0), float(x1 - 1), float(y1 - 1)},
                      {1.0f / float(size.width), 1.0f / float(size.height)}};
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &descriptors_.set, 0, nullptr);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);
}

}  // namespace likeness::engine
