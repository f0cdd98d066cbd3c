#pragma once
// One graphics pipeline for dynamic rendering, described by the few things the passes (eyeballs,
// mouth interior, face, composite, the camera view) differ in; everything else is fixed: triangle
// lists, no culling (lids and lips fold over), dynamic viewport and scissor, all four channels written.
#include <cstdint>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

#include "engine/handles.h"
#include "engine/pipeline.h"
#include "shared/face_params.h"

namespace likeness::engine {

class Context;

struct MeshPipelineDesc {
  VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::span<const VkVertexInputBindingDescription> bindings;
  std::span<const VkVertexInputAttributeDescription> attributes;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;
  uint32_t color_count = 1;  // colour targets, all color_format, all blended alike (the camera view writes 3)
  VkFormat depth_format = VK_FORMAT_UNDEFINED;  // UNDEFINED: no depth attachment, no depth test
  bool depth_write = true;
  bool blend_premultiplied_over = false;  // out = src + (1 - src.a) * dst (else: replace)
};

UniquePipeline make_mesh_pipeline(Context& context, const MeshPipelineDesc& desc, const std::string& name);

// The largest supported sample count <= wanted (1 if none).
VkSampleCountFlagBits pick_sample_count(uint32_t wanted, VkSampleCountFlags supported);

// A linear, clamp-to-edge sampler without mipmaps (textures here are drawn near 1:1).
UniqueSampler make_linear_sampler(Context& context, const std::string& name);

// The textured face pass that FaceRenderer and AvatarRenderer both draw: the albedo bound at
// binding 0 for the fragment shader, gpu::FaceParams pushed to both stages, and the face
// shaders' pipeline over the deformed mesh (binding 0: the motion pass's vec4 positions,
// binding 1: vec2 texture coordinates), depth-tested. Other pipelines may share its layout.
struct FacePass {
  SingleDescriptorSet descriptors;
  UniquePipelineLayout layout;
  UniquePipeline pipeline;
};
// `name` prefixes the objects' debug names (NAME_pipeline_layout, NAME_pipeline).
FacePass make_face_pass(Context& context, VkSampler sampler, VkImageView albedo, VkSampleCountFlagBits samples,
                        VkFormat color_format, VkFormat depth_format, const std::string& name);

// Inside a rendering: binds `pipeline` (the face pass's or one on its layout) with the pass's
// descriptor set and `params`, binds `vertex_buffers` from binding 0 and draws the indexed mesh.
void record_face_draw(VkCommandBuffer cmd, const FacePass& pass, VkPipeline pipeline, const gpu::FaceParams& params,
                      std::span<const VkBuffer> vertex_buffers, VkBuffer indices, uint32_t index_count);

}  // namespace likeness::engine
