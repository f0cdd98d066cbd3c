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

UniquePipelineLayout make_pipeline_layout(Context& context, VkDescriptorSetLayout set_layout,
                                          VkShaderStageFlags push_stages, uint32_t push_size,
                                          const std::string& name);

}  // namespace likeness::engine
