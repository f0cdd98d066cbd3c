#include "engine/face_renderer.h"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/pipeline.h"
#include "engine/vk_check.h"
#include "shaders/face_frag.spv.h"
#include "shaders/face_vert.spv.h"
#include "shared/face_params.h"

namespace likeness::engine {

static_assert(sizeof(gpu::FaceParams) == 80, "FaceParams layout must match the GLSL block");
static_assert(offsetof(gpu::FaceParams, light) == 64);

namespace {

VkSampleCountFlagBits pick_samples(uint32_t wanted, VkSampleCountFlags supported) {
  for (uint32_t s = 64; s > 1; s >>= 1)
    if (s <= wanted && (supported & s)) return static_cast<VkSampleCountFlagBits>(s);
  return VK_SAMPLE_COUNT_1_BIT;
}

}  // namespace

FaceRenderer::FaceRenderer(Context& context, const MotionModelData& model, const FaceMeshData& mesh,
                           const TextureView& texture, const RenderSettings& settings)
    : context_(context),
      settings_(settings),
      samples_(pick_samples(settings.samples, context.info().color_depth_sample_counts)),
      uploader_(context),
      motion_(context, uploader_, model),
      bounds_(model) {
  if (mesh.uvs.size() != size_t(model.vertex_count) * 2)
    throw std::invalid_argument("face mesh has " + std::to_string(mesh.uvs.size() / 2) + " texture coordinates for " +
                                std::to_string(model.vertex_count) + " vertices");
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
    throw std::invalid_argument("face mesh index count " + std::to_string(mesh.indices.size()) +
                                " is not a positive multiple of 3");
  for (size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= model.vertex_count)
      throw std::invalid_argument("face mesh index " + std::to_string(mesh.indices[i]) + " at position " +
                                  std::to_string(i) + " is out of range (" + std::to_string(model.vertex_count) +
                                  " vertices)");
  if (texture.width == 0 || texture.height == 0) throw std::invalid_argument("face texture is empty");
  const uint32_t max_side = context.limits().maxImageDimension2D;
  if (texture.width > max_side || texture.height > max_side)
    throw std::invalid_argument("face texture is " + std::to_string(texture.width) + "x" +
                                std::to_string(texture.height) + "; this device takes at most " +
                                std::to_string(max_side) + " per side (scale the image down)");

  uvs_ = uploader_.make_buffer(std::as_bytes(std::span(mesh.uvs)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "face_uvs");
  indices_ = uploader_.make_buffer(std::as_bytes(std::span(mesh.indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                   "face_indices");
  index_count_ = static_cast<uint32_t>(mesh.indices.size());
  albedo_ = uploader_.make_texture_rgba8(texture.width, texture.height, texture.rgba, "face_albedo");

  VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sampler_info.magFilter = sampler_info.minFilter = VK_FILTER_LINEAR;
  sampler_info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW =
      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler_info.maxLod = 0.0f;
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(context.device(), &sampler_info, nullptr, &sampler));
  sampler_ = UniqueSampler(context.device(), sampler);
  context.set_name(sampler, VK_OBJECT_TYPE_SAMPLER, "face_albedo_sampler");

  create_pipeline();
  create_targets(settings.width, settings.height);
}

void FaceRenderer::create_targets(uint32_t width, uint32_t height) {
  if (width == 0 || height == 0 || width > context_.limits().maxImageDimension2D ||
      height > context_.limits().maxImageDimension2D)
    throw std::invalid_argument("render size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside what the device supports");
  ImageDesc resolved{width, height, kColorFormat,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                         VK_IMAGE_USAGE_SAMPLED_BIT,
                     VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT};
  resolved_ = Image(context_, resolved, "face_color_resolved");
  if (samples_ != VK_SAMPLE_COUNT_1_BIT) {
    ImageDesc msaa{width, height, kColorFormat,
                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples_,
                   VK_IMAGE_ASPECT_COLOR_BIT};
    color_msaa_ = Image(context_, msaa, "face_color_msaa");
  }
  ImageDesc depth{width, height, kDepthFormat,
                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, samples_,
                  VK_IMAGE_ASPECT_DEPTH_BIT};
  depth_ = Image(context_, depth, "face_depth");
}

void FaceRenderer::resize(uint32_t width, uint32_t height, FrameRing& frames) {
  if (width == resolved_.desc().width && height == resolved_.desc().height) return;
  frames.retire(std::move(resolved_));
  frames.retire(std::move(color_msaa_));
  frames.retire(std::move(depth_));
  create_targets(width, height);
}

void FaceRenderer::create_pipeline() {
  const VkDevice device = context_.device();
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  descriptors_ = make_single_descriptor_set(context_, {&binding, 1}, "face");
  const VkDescriptorSet set = descriptors_.set;
  VkDescriptorImageInfo image_info{sampler_, albedo_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = 0;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image_info;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);

  layout_ = make_pipeline_layout(context_, descriptors_.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(gpu::FaceParams),
                                 "face_pipeline_layout");
  const UniqueShaderModule vert = make_shader_module(context_, likeness_spirv_face_vert, "face_vert");
  const UniqueShaderModule frag = make_shader_module(context_, likeness_spirv_face_frag, "face_frag");
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vert;
  stages[0].pName = "main";
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = frag;
  stages[1].pName = "main";

  const std::array<VkVertexInputBindingDescription, 2> vertex_bindings{{
      {0, 16, VK_VERTEX_INPUT_RATE_VERTEX},  // deformed positions (compute output)
      {1, 8, VK_VERTEX_INPUT_RATE_VERTEX},   // texture coordinates
  }};
  const std::array<VkVertexInputAttributeDescription, 2> attributes{{
      {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
      {1, 1, VK_FORMAT_R32G32_SFLOAT, 0},
  }};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = static_cast<uint32_t>(vertex_bindings.size());
  vertex_input.pVertexBindingDescriptions = vertex_bindings.data();
  vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
  vertex_input.pVertexAttributeDescriptions = attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;  // lips and lids fold over; the mouth interior sits behind
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = samples_;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                    VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &blend_attachment;
  const std::array<VkDynamicState, 2> dynamic_states{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = static_cast<uint32_t>(dynamic_states.size());
  dynamic.pDynamicStates = dynamic_states.data();

  const VkFormat color_format = kColorFormat;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &color_format;
  rendering.depthAttachmentFormat = kDepthFormat;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = static_cast<uint32_t>(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout_;
  VkPipeline pipeline;
  VK_CHECK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  pipeline_ = UniquePipeline(device, pipeline);
  context_.set_name(pipeline, VK_OBJECT_TYPE_PIPELINE, "face_pipeline");
}

void FaceRenderer::record(VkCommandBuffer cmd, const FaceFrameInput& input) const {
  motion_.record(cmd, input.mode_weights, input.blend_weights);

  const bool msaa = samples_ != VK_SAMPLE_COUNT_1_BIT;
  // Previous contents are discarded (UNDEFINED); the stage masks order this frame's writes after
  // the previous frame's resolve and the presenter's copy out of the resolved image.
  const VkPipelineStageFlags2 prior = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
  const VkAccessFlags2 color_write = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  transition_image(cmd, resolved_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, prior, VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, color_write);
  if (msaa)
    transition_image(cmd, color_msaa_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, color_write);
  transition_image(cmd, depth_, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_NONE,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

  const VkExtent2D extent = resolved_.extent();
  // With MSAA, only the face's conservative screen rectangle is cleared, rasterised and resolved
  // at full sample rate; the rest of the output gets a cheap single-sample clear first.
  VkRect2D area{{0, 0}, extent};
  if (msaa) {
    area = bounds_.screen_rect(input.clip_from_model, extent, input.mode_weights, input.blend_weights);
    const bool whole = area.extent.width == extent.width && area.extent.height == extent.height;
    if (!whole) {
      clear_output(cmd);
      if (area.extent.width == 0 || area.extent.height == 0) return;  // face off screen
      VkMemoryBarrier2 after_clear{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
      after_clear.srcStageMask = after_clear.dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
      after_clear.srcAccessMask = after_clear.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
      VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
      dep.memoryBarrierCount = 1;
      dep.pMemoryBarriers = &after_clear;
      vkCmdPipelineBarrier2(cmd, &dep);
    }
  }

  const glm::vec4 c = settings_.clear_color;
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = msaa ? color_msaa_.view() : resolved_.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{c.r, c.g, c.b, c.a}};
  if (msaa) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = resolved_.view();
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depth_.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};

  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = area;
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);

  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor = area;
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &descriptors_.set, 0, nullptr);
  gpu::FaceParams params{input.clip_from_model, input.light};
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params), &params);
  const std::array<VkBuffer, 2> buffers{motion_.deformed_positions(), uvs_.get()};
  const std::array<VkDeviceSize, 2> offsets{0, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, buffers.data(), offsets.data());
  vkCmdBindIndexBuffer(cmd, indices_, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, index_count_, 1, 0, 0, 0);
  vkCmdEndRendering(cmd);
}

void FaceRenderer::clear_output(VkCommandBuffer cmd) const {
  const glm::vec4 c = settings_.clear_color;
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = resolved_.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{c.r, c.g, c.b, c.a}};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, resolved_.extent()};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  vkCmdBeginRendering(cmd, &rendering);
  vkCmdEndRendering(cmd);
}

}  // namespace likeness::engine
