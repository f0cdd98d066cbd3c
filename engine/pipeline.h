#pragma once
// Shader modules from SPIR-V embedded at build time, and the small descriptor helpers the passes
// share.
#include <cstdint>
#include <span>
#include <string>

#include "engine/handles.h"

namespace likeness::engine {

class Context;

UniqueShaderModule make_shader_module(Context& context, std::span<const uint32_t> spirv, const std::string& name);

// One descriptor set with its own layout and pool, for passes whose bindings never change.
struct SingleDescriptorSet {
  UniqueDescriptorSetLayout layout;
  UniqueDescriptorPool pool;
  VkDescriptorSet set = VK_NULL_HANDLE;
};
SingleDescriptorSet make_single_descriptor_set(Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings,
                                               const std::string& name);

// Points `binding` of `set` at `view` (SHADER_READ_ONLY_OPTIMAL) read through `sampler`: the one
// kind of descriptor the passes write more than once.
void write_sampled_image(Context& context, VkDescriptorSet set, uint32_t binding, VkSampler sampler, VkImageView view);

UniquePipelineLayout make_pipeline_layout(Context& context, VkDescriptorSetLayout set_layout,
                                          VkShaderStageFlags push_stages, uint32_t push_size,
                                          const std::string& name);

}  // namespace likeness::engine
