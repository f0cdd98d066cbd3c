#include "engine/motion_pass.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/upload.h"
#include "engine/vk_check.h"
#include "shaders/motion_model_comp.spv.h"
#include "shared/motion_params.h"

namespace likeness::engine {

static_assert(sizeof(gpu::MotionParams) == 96, "MotionParams layout must match the GLSL block");
static_assert(offsetof(gpu::MotionParams, weights) == 16);

MotionPass::MotionPass(Context& context, Uploader& uploader, const MotionModelData& model)
    : vertex_count_(model.vertex_count), mode_count_(model.mode_count), blend_count_(model.blend_shape_count) {
  validate_motion_model(model);
  const VkDevice device = context.device();
  base_ = uploader.make_buffer(std::as_bytes(std::span(model.base_xyz)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               "motion_base_positions");
  fields_ = uploader.make_buffer(std::as_bytes(std::span(model.fields_xyz)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                 "motion_basis_fields");
  deformed_ = Buffer(context, VkDeviceSize(model.vertex_count) * 16,
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                         VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     MemoryUse::GpuOnly, "motion_deformed_positions");

  std::array<VkDescriptorSetLayoutBinding, 3> bindings{};
  for (uint32_t i = 0; i < bindings.size(); ++i)
    bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  descriptors_ = make_single_descriptor_set(context, bindings, "motion");
  const VkDescriptorSet set = descriptors_.set;

  const std::array<VkDescriptorBufferInfo, 3> infos{{{base_, 0, VK_WHOLE_SIZE},
                                                      {fields_, 0, VK_WHOLE_SIZE},
                                                      {deformed_, 0, VK_WHOLE_SIZE}}};
  std::array<VkWriteDescriptorSet, 3> writes{};
  for (uint32_t i = 0; i < writes.size(); ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);

  layout_ = make_pipeline_layout(context, descriptors_.layout, VK_SHADER_STAGE_COMPUTE_BIT, sizeof(gpu::MotionParams),
                                 "motion_pipeline_layout");
  const UniqueShaderModule shader = make_shader_module(context, likeness_spirv_motion_model_comp, "motion_model_comp");
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = shader;
  info.stage.pName = "main";
  info.layout = layout_;
  VkPipeline pipeline;
  VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  pipeline_ = UniquePipeline(device, pipeline);
  context.set_name(pipeline, VK_OBJECT_TYPE_PIPELINE, "motion_model_pipeline");
}

void MotionPass::record(VkCommandBuffer cmd, std::span<const float> mode_weights,
                        std::span<const float> blend_weights) const {
  gpu::MotionParams params{};
  params.vertex_count = vertex_count_;
  params.field_count = mode_count_ + blend_count_;
  float* weights = &params.weights[0].x;
  std::copy_n(mode_weights.begin(), std::min<size_t>(mode_weights.size(), mode_count_), weights);
  std::copy_n(blend_weights.begin(), std::min<size_t>(blend_weights.size(), blend_count_), weights + mode_count_);

  // The previous frame may still be reading the positions as vertices (write-after-read).
  buffer_barrier(cmd, deformed_, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &descriptors_.set, 0, nullptr);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
  vkCmdDispatch(cmd, (vertex_count_ + LIKENESS_MOTION_WORKGROUP_SIZE - 1) / LIKENESS_MOTION_WORKGROUP_SIZE, 1, 1);
  buffer_barrier(cmd, deformed_, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace likeness::engine
