#include "engine/mouth_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/mesh_pipeline.h"
#include "engine/upload.h"
#include "shaders/mouth_frag.spv.h"
#include "shaders/mouth_vert.spv.h"
#include "shared/avatar_params.h"

namespace likeness::engine {

static_assert(sizeof(gpu::MouthParams) == 64);

namespace {

// The vertex layout of mouth.vert: the anchor's base position is looked up here, once, so the
// shader needs only the deformed buffer.
struct GpuMouthVertex {
  float rest[3];
  float weight;
  float anchor_base[3];
  uint32_t anchor;
  float color[4];
};
static_assert(sizeof(GpuMouthVertex) == 48);

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

MouthPass::MouthPass(Context& context, Uploader& uploader, const MouthGeometry& geometry,
                     const MotionModelData& model, VkBuffer deformed_positions, VkSampleCountFlagBits samples,
                     VkFormat color_format, VkFormat depth_format)
    : context_(context), samples_(samples), color_format_(color_format), depth_format_(depth_format) {
  if (geometry.indices.size() % 3 != 0)
    throw std::invalid_argument("mouth geometry index count " + std::to_string(geometry.indices.size()) +
                                " is not a multiple of 3");
  std::vector<GpuMouthVertex> vertices;
  vertices.reserve(geometry.vertices.size());
  for (size_t i = 0; i < geometry.vertices.size(); ++i) {
    const MouthVertex& v = geometry.vertices[i];
    const std::string which = "mouth vertex " + std::to_string(i);
    if (v.anchor >= model.vertex_count)
      throw std::invalid_argument(which + " is anchored to face vertex " + std::to_string(v.anchor) +
                                  " but the face has " + std::to_string(model.vertex_count) + " vertices");
    if (!finite(v.position) || !std::isfinite(v.weight) || !finite(glm::vec3(v.color)))
      throw std::invalid_argument(which + " has a non-finite position, weight or colour");
    const float* base = &model.base_xyz[size_t(v.anchor) * 3];
    vertices.push_back({{v.position.x, v.position.y, v.position.z},
                        v.weight,
                        {base[0], base[1], base[2]},
                        v.anchor,
                        {v.color.r, v.color.g, v.color.b, v.color.a}});
    lo_ = i == 0 ? v.position : glm::min(lo_, v.position);
    hi_ = i == 0 ? v.position : glm::max(hi_, v.position);
    max_weight_ = std::max(max_weight_, std::abs(v.weight));
  }
  for (size_t i = 0; i < geometry.indices.size(); ++i)
    if (geometry.indices[i] >= geometry.vertices.size())
      throw std::invalid_argument("mouth geometry index " + std::to_string(geometry.indices[i]) + " at position " +
                                  std::to_string(i) + " is out of range (" +
                                  std::to_string(geometry.vertices.size()) + " vertices)");
  if (geometry.empty()) return;  // no mouth interior: nothing to draw

  vertices_ = uploader.make_buffer(std::as_bytes(std::span(vertices)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                   "mouth_vertices");
  indices_ = uploader.make_buffer(std::as_bytes(std::span(geometry.indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                  "mouth_indices");
  index_count_ = static_cast<uint32_t>(geometry.indices.size());

  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT,
                                             nullptr};
  descriptors_ = make_single_descriptor_set(context, {&binding, 1}, "mouth");
  VkDescriptorBufferInfo buffer_info{deformed_positions, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = descriptors_.set;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write.pBufferInfo = &buffer_info;
  vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);

  layout_ = make_pipeline_layout(context, descriptors_.layout, VK_SHADER_STAGE_VERTEX_BIT, sizeof(gpu::MouthParams),
                                 "mouth_pipeline_layout");
  pipeline_ = make_pipeline(samples);
}

UniquePipeline MouthPass::make_pipeline(VkSampleCountFlagBits samples) const {
  const UniqueShaderModule vert = make_shader_module(context_, likeness_spirv_mouth_vert, "mouth_vert");
  const UniqueShaderModule frag = make_shader_module(context_, likeness_spirv_mouth_frag, "mouth_frag");
  const VkVertexInputBindingDescription vertex_binding{0, sizeof(GpuMouthVertex), VK_VERTEX_INPUT_RATE_VERTEX};
  const std::array<VkVertexInputAttributeDescription, 4> attributes{{
      {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(GpuMouthVertex, rest)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuMouthVertex, anchor_base)},
      {2, 0, VK_FORMAT_R32_UINT, offsetof(GpuMouthVertex, anchor)},
      {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(GpuMouthVertex, color)},
  }};
  const MeshPipelineDesc desc{.vertex = vert, .fragment = frag, .layout = layout_, .bindings = {&vertex_binding, 1},
                              .attributes = attributes, .samples = samples, .color_format = color_format_,
                              .depth_format = depth_format_};
  return make_mesh_pipeline(context_, desc, samples == samples_ ? "mouth_pipeline" : "mouth_face_space_pipeline");
}

void MouthPass::record(VkCommandBuffer cmd, const glm::mat4& clip_from_model) const {
  draw(cmd, pipeline_, clip_from_model);
}

void MouthPass::create_face_space_pipeline() {
  if (empty() || samples_ == VK_SAMPLE_COUNT_1_BIT || face_space_pipeline_) return;
  face_space_pipeline_ = make_pipeline(VK_SAMPLE_COUNT_1_BIT);
}

void MouthPass::record_face_space(VkCommandBuffer cmd, const glm::mat4& clip_from_model) const {
  if (empty()) return;
  if (samples_ != VK_SAMPLE_COUNT_1_BIT && !face_space_pipeline_)
    throw std::logic_error("mouth record_face_space before create_face_space_pipeline");
  draw(cmd, samples_ == VK_SAMPLE_COUNT_1_BIT ? pipeline_.get() : face_space_pipeline_.get(), clip_from_model);
}

void MouthPass::draw(VkCommandBuffer cmd, VkPipeline pipeline, const glm::mat4& clip_from_model) const {
  if (empty()) return;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &descriptors_.set, 0, nullptr);
  const gpu::MouthParams params{clip_from_model};
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(params), &params);
  const VkBuffer buffer = vertices_.get();
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
  vkCmdBindIndexBuffer(cmd, indices_, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, index_count_, 1, 0, 0, 0);
}

}  // namespace likeness::engine
