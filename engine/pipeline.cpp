#include "engine/pipeline.h"

#include <vector>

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

SingleDescriptorSet make_single_descriptor_set(Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings,
                                               const std::string& name) {
  const VkDevice device = context.device();
  SingleDescriptorSet out;
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = static_cast<uint32_t>(bindings.size());
  set_info.pBindings = bindings.data();
  VkDescriptorSetLayout layout;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &layout));
  out.layout = UniqueDescriptorSetLayout(device, layout);
  context.set_name(layout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, name + "_set_layout");

  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& b : bindings) sizes.push_back({b.descriptorType, b.descriptorCount});
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = static_cast<uint32_t>(sizes.size());
  pool_info.pPoolSizes = sizes.data();
  VkDescriptorPool pool;
  VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool));
  out.pool = UniqueDescriptorPool(device, pool);
  context.set_name(pool, VK_OBJECT_TYPE_DESCRIPTOR_POOL, name + "_descriptor_pool");

  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layout;
  VK_CHECK(vkAllocateDescriptorSets(device, &alloc, &out.set));
  context.set_name(out.set, VK_OBJECT_TYPE_DESCRIPTOR_SET, name + "_descriptors");
  return out;
}

void write_sampled_image(Context& context, VkDescriptorSet set, uint32_t binding, VkSampler sampler, VkImageView view) {
  const VkDescriptorImageInfo image{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image;
  vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);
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
