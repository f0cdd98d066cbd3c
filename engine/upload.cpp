#include "engine/upload.h"

#include <cstring>

#include "engine/context.h"
#include "engine/vk_check.h"

namespace likeness::engine {

Uploader::Uploader(Context& context) : context_(context) {
  VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  info.queueFamilyIndex = context.queue_family();
  VkCommandPool pool;
  VK_CHECK(vkCreateCommandPool(context.device(), &info, nullptr, &pool));
  pool_ = UniqueCommandPool(context.device(), pool);
  context.set_name(pool, VK_OBJECT_TYPE_COMMAND_POOL, "upload_pool");
}

template <typename Record>
void Uploader::run_once(Record&& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd;
  VK_CHECK(vkAllocateCommandBuffers(context_.device(), &alloc, &cmd));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));

  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence raw_fence;
  VK_CHECK(vkCreateFence(context_.device(), &fence_info, nullptr, &raw_fence));
  UniqueFence fence(context_.device(), raw_fence);
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submit, raw_fence));
  VK_CHECK(vkWaitForFences(context_.device(), 1, &raw_fence, VK_TRUE, UINT64_MAX));
  vkFreeCommandBuffers(context_.device(), pool_, 1, &cmd);
}

Buffer Uploader::make_buffer(std::span<const std::byte> bytes, VkBufferUsageFlags usage, const std::string& name) {
  const VkDeviceSize size = bytes.empty() ? 16 : bytes.size();
  Buffer buffer(context_, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::GpuOnly, name);
  if (bytes.empty()) return buffer;
  Buffer staging(context_, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload, name + "_staging");
  std::memcpy(staging.mapped(), bytes.data(), bytes.size());
  run_once([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, staging, buffer, 1, &region);
  });
  return buffer;
}

Image Uploader::make_texture_rgba8(uint32_t width, uint32_t height, std::span<const uint8_t> pixels,
                                   const std::string& name) {
  if (pixels.size() != size_t(width) * height * 4)
    throw VulkanError("texture '" + name + "': pixel data does not match " + std::to_string(width) + "x" +
                      std::to_string(height) + " RGBA8");
  ImageDesc desc;
  desc.width = width;
  desc.height = height;
  desc.format = VK_FORMAT_R8G8B8A8_UNORM;  // photo values pass through unchanged to the UNORM target
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  Image image(context_, desc, name);
  Buffer staging(context_, pixels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload, name + "_staging");
  std::memcpy(staging.mapped(), pixels.data(), pixels.size());
  run_once([&](VkCommandBuffer cmd) {
    transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                     VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyBufferToImage(cmd, staging, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    transition_image(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });
  return image;
}

}  // namespace likeness::engine
