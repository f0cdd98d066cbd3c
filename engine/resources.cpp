#include "engine/resources.h"

#include <utility>

#include "engine/context.h"
#include "engine/vk_check.h"

namespace likeness::engine {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               const std::string& name)
    : context_(&context), size_(size), name_(name) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(context.device(), &info, nullptr, &buffer_));
  context.set_name(buffer_, VK_OBJECT_TYPE_BUFFER, name);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(context.device(), buffer_, &req);
  VkMemoryPropertyFlags required = 0, preferred = 0;
  switch (use) {
    case MemoryUse::GpuOnly: preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
    case MemoryUse::Upload:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::Readback:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  try {
    allocation_ = context.allocator().allocate(req, required, preferred, ResourceKind::Linear);
  } catch (...) {
    vkDestroyBuffer(context.device(), buffer_, nullptr);
    throw;
  }
  VK_CHECK(vkBindBufferMemory(context.device(), buffer_, allocation_.memory, allocation_.offset));
  coherent_ = use != MemoryUse::Readback;  // Upload requires coherent; readback may be cached only
}

Buffer::Buffer(Buffer&& other) noexcept { *this = std::move(other); }

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    context_ = other.context_;
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    allocation_ = std::exchange(other.allocation_, Allocation{});
    size_ = other.size_;
    coherent_ = other.coherent_;
    name_ = std::move(other.name_);
  }
  return *this;
}

Buffer::~Buffer() { release(); }

void Buffer::release() {
  if (buffer_) {
    vkDestroyBuffer(context_->device(), buffer_, nullptr);
    context_->allocator().free(allocation_);
  }
  buffer_ = VK_NULL_HANDLE;
  allocation_ = {};
}

// The mapped range of this allocation, from its offset rounded down to nonCoherentAtomSize (as
// the spec requires) to the end of the block.
static VkMappedMemoryRange mapped_range(const Context& context, const Allocation& allocation) {
  const VkDeviceSize atom = context.limits().nonCoherentAtomSize;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = allocation.memory;
  range.offset = allocation.offset / atom * atom;
  range.size = VK_WHOLE_SIZE;
  return range;
}

void Buffer::invalidate_for_read() const {
  if (coherent_ || !allocation_.mapped) return;
  const VkMappedMemoryRange range = mapped_range(*context_, allocation_);
  VK_CHECK(vkInvalidateMappedMemoryRanges(context_->device(), 1, &range));
}

void Buffer::flush_after_write() const {
  if (coherent_ || !allocation_.mapped) return;
  const VkMappedMemoryRange range = mapped_range(*context_, allocation_);
  VK_CHECK(vkFlushMappedMemoryRanges(context_->device(), 1, &range));
}

Image::Image(Context& context, const ImageDesc& desc, const std::string& name)
    : context_(&context), desc_(desc) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.width, desc.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = desc.samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(context.device(), &info, nullptr, &image_));
  context.set_name(image_, VK_OBJECT_TYPE_IMAGE, name);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(context.device(), image_, &req);
  try {
    allocation_ = context.allocator().allocate(req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                               ResourceKind::Optimal);
  } catch (...) {
    vkDestroyImage(context.device(), image_, nullptr);
    throw;
  }
  VK_CHECK(vkBindImageMemory(context.device(), image_, allocation_.memory, allocation_.offset));

  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image_;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = desc.format;
  view_info.subresourceRange = {desc.aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(context.device(), &view_info, nullptr, &view));
  view_ = UniqueImageView(context.device(), view);
  context.set_name(view, VK_OBJECT_TYPE_IMAGE_VIEW, name + "_view");
}

Image::Image(Image&& other) noexcept { *this = std::move(other); }

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    release();
    context_ = other.context_;
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    view_ = std::move(other.view_);
    allocation_ = std::exchange(other.allocation_, Allocation{});
    desc_ = other.desc_;
  }
  return *this;
}

Image::~Image() { release(); }

void Image::release() {
  view_.reset();
  if (image_) {
    vkDestroyImage(context_->device(), image_, nullptr);
    context_->allocator().free(allocation_);
  }
  image_ = VK_NULL_HANDLE;
  allocation_ = {};
}

void transition_image(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                      VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                      VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = src_stage;
  barrier.srcAccessMask = src_access;
  barrier.dstStageMask = dst_stage;
  barrier.dstAccessMask = dst_access;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void buffer_barrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 src_stage,
                    VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkBufferMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  barrier.srcStageMask = src_stage;
  barrier.srcAccessMask = src_access;
  barrier.dstStageMask = dst_stage;
  barrier.dstAccessMask = dst_access;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = buffer;
  barrier.offset = 0;
  barrier.size = VK_WHOLE_SIZE;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.bufferMemoryBarrierCount = 1;
  dep.pBufferMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace likeness::engine
