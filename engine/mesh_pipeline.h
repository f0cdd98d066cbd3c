#pragma once
// One graphics pipeline for dynamic rendering, described by the few things the avatar's passes
// (eyeballs, mouth interior, face, composite) differ in; everything else is fixed: triangle
// lists, no culling (lids and lips fold over), dynamic viewport and scissor, one colour target.
#include <cstdint>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

#include "engine/handles.h"

namespace likeness::engine {

class Context;

struct MeshPipelineDesc {
  VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::span<const VkVertexInputBindingDescription> bindings;
  std::span<const VkVertexInputAttributeDescription> attributes;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;  // UNDEFINED: no depth attachment, no depth test
  bool depth_write = true;
  bool blend_premultiplied_over = false;  // out = src + (1 - src.a) * dst (else: replace)
};

UniquePipeline make_mesh_pipeline(Context& context, const MeshPipelineDesc& desc, const std::string& name);

// The largest supported sample count <= wanted (1 if none).
VkSampleCountFlagBits pick_sample_count(uint32_t wanted, VkSampleCountFlags supported);

// A linear, clamp-to-edge sampler without mipmaps (textures here are drawn near 1:1).
UniqueSampler make_linear_sampler(Context& context, const std::string& name);

}  // namespace likeness::engine
