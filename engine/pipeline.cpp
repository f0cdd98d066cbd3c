#include "engine/pipeline.h"

#include "engine/context.h"
#include "engine/vk_check.h"

namespace likeness::engine {

UniqueShaderModule make_shader_module(Context& context, std::span<const uint32_t> spirv, const std::string& name) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module;
  VK_CHECK(vkCreateShaderModule(context.device(), &info, nullptr, &module));
  context.set_name(module, VK_OBJECT_TYPE_SHADER_MODULE, name);
  return UniqueShaderModule(context.device(), module);
}

UniquePipelineLayout make_pipeline_layout(Context& context, VkDescriptorSetLayout set_layout,
                                          VkShaderStageFlags push_stages, uint32_t push_size,
                                          const std::string& name) {
  VkPushConstantRange range{push_stages, 0, push_size};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = set_layout ? 1u : 0u;
  info.pSetLayouts = &set_layout;
  info.pushConstantRangeCount = push_size ? 1u : 0u;
  info.pPushConstantRanges = &range;
  VkPipelineLayout layout;
  VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
  context.set_name(layout, VK_OBJECT_TYPE_PIPELINE_LAYOUT, name);
  return UniquePipelineLayout(context.device(), layout);
}

}  // namespace likeness::engine
