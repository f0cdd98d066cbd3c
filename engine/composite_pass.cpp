#include "engine/composite_pass.h"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/mesh_pipeline.h"
#include "engine/upload.h"
#include "engine/vk_check.h"
#include "shaders/composite_frag.spv.h"
#include "shaders/composite_vert.spv.h"
#include "shaders/layer_over_frag.spv.h"

namespace likeness::engine {

static_assert(sizeof(gpu::CompositeParams) == 32);

namespace {

const std::array<VkDescriptorSetLayoutBinding, 2> kBindings{{
    {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
}};

}  // namespace

CompositePass::CompositePass(Context& context, Uploader& uploader, uint32_t photo_width, uint32_t photo_height,
                             std::span<const uint8_t> photo_rgba, VkFormat color_format)
    : context_(context), has_photo_(photo_width > 0 && photo_height > 0) {
  if (has_photo_) {
    const uint32_t max_side = context.limits().maxImageDimension2D;
    if (photo_width > max_side || photo_height > max_side)
      throw std::invalid_argument("background photo is " + std::to_string(photo_width) + "x" +
                                  std::to_string(photo_height) + "; this device takes at most " +
                                  std::to_string(max_side) + " per side (scale the image down)");
    if (photo_rgba.size() != size_t(photo_width) * photo_height * 4)
      throw std::invalid_argument("background photo has " + std::to_string(photo_rgba.size()) + " bytes for " +
                                  std::to_string(photo_width) + "x" + std::to_string(photo_height) +
                                  " RGBA pixels");
    photo_ = uploader.make_texture_rgba8(photo_width, photo_height, photo_rgba, "background_photo");
  } else {
    // A descriptor must point at something; the shader never samples it (uv is kept outside).
    const std::array<uint8_t, 4> black{0, 0, 0, 255};
    photo_ = uploader.make_texture_rgba8(1, 1, black, "background_none");
  }
  sampler_ = make_linear_sampler(context, "composite_sampler");  // the layer is read by texelFetch

  descriptors_ = make_single_descriptor_set(context, kBindings, "composite");
  layout_ = make_pipeline_layout(context, descriptors_.layout, VK_SHADER_STAGE_FRAGMENT_BIT,
                                 sizeof(gpu::CompositeParams), "composite_pipeline_layout");
  const UniqueShaderModule vert = make_shader_module(context, likeness_spirv_composite_vert, "composite_vert");
  const UniqueShaderModule frag = make_shader_module(context, likeness_spirv_composite_frag, "composite_frag");
  MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = layout_, .color_format = color_format};
  pipeline_ = make_mesh_pipeline(context, desc, "composite_pipeline");
  const UniqueShaderModule over = make_shader_module(context, likeness_spirv_layer_over_frag, "layer_over_frag");
  desc.fragment = over;
  desc.blend_premultiplied_over = true;
  over_pipeline_ = make_mesh_pipeline(context, desc, "layer_over_pipeline");
}

void CompositePass::bind_layer(const Image& layer, FrameRing* frames) {
  // A set that a pending frame uses must not be updated: write a fresh one and retire the old.
  SingleDescriptorSet fresh = make_single_descriptor_set(context_, kBindings, "composite");
  write_sampled_image(context_, fresh.set, 0, sampler_, photo_.view());
  write_sampled_image(context_, fresh.set, 1, sampler_, layer.view());
  if (frames) frames->retire(std::move(descriptors_));
  descriptors_ = std::move(fresh);
}

void CompositePass::record_background(VkCommandBuffer cmd, const glm::vec4& photo_uv_from_ndc,
                                      const glm::vec4& border) const {
  gpu::CompositeParams params;
  params.uv_from_ndc = has_photo_ ? photo_uv_from_ndc : glm::vec4(0.0f, 0.0f, -1.0f, -1.0f);
  params.border = border;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &descriptors_.set, 0, nullptr);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params), &params);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

void CompositePass::record_over(VkCommandBuffer cmd) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, over_pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &descriptors_.set, 0, nullptr);
  vkCmdDraw(cmd, 3, 1, 0, 0);
}

}  // namespace likeness::engine
