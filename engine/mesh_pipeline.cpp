#include "engine/mesh_pipeline.h"

#include <array>
#include <stdexcept>
#include <vector>

#include "engine/context.h"
#include "engine/vk_check.h"
#include "shaders/face_frag.spv.h"
#include "shaders/face_vert.spv.h"

namespace likeness::engine {

VkSampleCountFlagBits pick_sample_count(uint32_t wanted, VkSampleCountFlags supported) {
  for (uint32_t s = 64; s > 1; s >>= 1)
    if (s <= wanted && (supported & s)) return static_cast<VkSampleCountFlagBits>(s);
  return VK_SAMPLE_COUNT_1_BIT;
}

UniqueSampler make_linear_sampler(Context& context, const std::string& name) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.maxLod = 0.0f;
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
  context.set_name(sampler, VK_OBJECT_TYPE_SAMPLER, name);
  return UniqueSampler(context.device(), sampler);
}

UniquePipeline make_mesh_pipeline(Context& context, const MeshPipelineDesc& desc, const std::string& name) {
  if (desc.color_count == 0) throw std::invalid_argument("mesh pipeline " + name + ": no colour target");
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = desc.vertex;
  stages[0].pName = "main";
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = desc.fragment;
  stages[1].pName = "main";

  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = static_cast<uint32_t>(desc.bindings.size());
  vertex_input.pVertexBindingDescriptions = desc.bindings.data();
  vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(desc.attributes.size());
  vertex_input.pVertexAttributeDescriptions = desc.attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = desc.samples;
  const bool has_depth = desc.depth_format != VK_FORMAT_UNDEFINED;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = has_depth ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = has_depth && desc.depth_write ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  if (desc.blend_premultiplied_over) {
    blend_attachment.blendEnable = VK_TRUE;
    blend_attachment.srcColorBlendFactor = blend_attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend_attachment.dstColorBlendFactor = blend_attachment.dstAlphaBlendFactor =
        VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend_attachment.colorBlendOp = blend_attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  blend_attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                    VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  const std::vector<VkPipelineColorBlendAttachmentState> blend_attachments(desc.color_count, blend_attachment);
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = desc.color_count;
  blend.pAttachments = blend_attachments.data();
  const std::array<VkDynamicState, 2> dynamic_states{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = static_cast<uint32_t>(dynamic_states.size());
  dynamic.pDynamicStates = dynamic_states.data();

  const std::vector<VkFormat> color_formats(desc.color_count, desc.color_format);
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = desc.color_count;
  rendering.pColorAttachmentFormats = color_formats.data();
  rendering.depthAttachmentFormat = desc.depth_format;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = static_cast<uint32_t>(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = has_depth ? &depth : nullptr;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = desc.layout;
  VkPipeline pipeline;
  VK_CHECK(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  context.set_name(pipeline, VK_OBJECT_TYPE_PIPELINE, name);
  return UniquePipeline(context.device(), pipeline);
}

FacePass make_face_pass(Context& context, VkSampler sampler, VkImageView albedo, VkSampleCountFlagBits samples,
                        VkFormat color_format, VkFormat depth_format, const std::string& name) {
  FacePass pass;
  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                             VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  pass.descriptors = make_single_descriptor_set(context, {&binding, 1}, name);
  write_sampled_image(context, pass.descriptors.set, 0, sampler, albedo);

  pass.layout = make_pipeline_layout(context, pass.descriptors.layout,
                                     VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                                     sizeof(gpu::FaceParams), name + "_pipeline_layout");
  const UniqueShaderModule vert = make_shader_module(context, likeness_spirv_face_vert, "face_vert");
  const UniqueShaderModule frag = make_shader_module(context, likeness_spirv_face_frag, "face_frag");
  const std::array<VkVertexInputBindingDescription, 2> bindings{{
      {0, 16, VK_VERTEX_INPUT_RATE_VERTEX},  // deformed positions (compute output)
      {1, 8, VK_VERTEX_INPUT_RATE_VERTEX},   // texture coordinates
  }};
  const std::array<VkVertexInputAttributeDescription, 2> attributes{{
      {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
      {1, 1, VK_FORMAT_R32G32_SFLOAT, 0},
  }};
  const MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = pass.layout, .bindings = bindings,
                              .attributes = attributes, .samples = samples, .color_format = color_format,
                              .depth_format = depth_format};
  pass.pipeline = make_mesh_pipeline(context, desc, name + "_pipeline");
  return pass;
}

void record_face_draw(VkCommandBuffer cmd, const FacePass& pass, VkPipeline pipeline, const gpu::FaceParams& params,
                      std::span<const VkBuffer> vertex_buffers, VkBuffer indices, uint32_t index_count) {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout, 0, 1, &pass.descriptors.set, 0, nullptr);
  vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(params),
                     &params);
  static constexpr std::array<VkDeviceSize, 4> kNoOffsets{};  // every buffer from its start
  if (vertex_buffers.size() > kNoOffsets.size()) throw std::logic_error("record_face_draw: too many vertex buffers");
  vkCmdBindVertexBuffers(cmd, 0, uint32_t(vertex_buffers.size()), vertex_buffers.data(), kNoOffsets.data());
  vkCmdBindIndexBuffer(cmd, indices, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, index_count, 1, 0, 0, 0);
}

}  // namespace likeness::engine
