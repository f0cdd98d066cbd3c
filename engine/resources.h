#pragma once
// Buffers and images that own their memory (from the engine's Allocator) and carry a debug name.
#include <cstdint>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

#include "engine/handles.h"
#include "engine/memory.h"

namespace likeness::engine {

class Context;

enum class MemoryUse {
  GpuOnly,   // device-local, filled by staging uploads or by the GPU
  Upload,    // host-visible, written by the CPU each frame or for staging
  Readback,  // host-visible (cached when possible), read by the CPU
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
         const std::string& name);
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  ~Buffer();

  VkBuffer get() const { return buffer_; }
  operator VkBuffer() const { return buffer_; }  // NOLINT
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return allocation_.mapped; }
  // For host-visible buffers; invalidates non-coherent memory before CPU reads.
  void invalidate_for_read() const;
  void flush_after_write() const;
  const std::string& name() const { return name_; }

 private:
  void release();
  Context* context_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  Allocation allocation_;
  VkDeviceSize size_ = 0;
  bool coherent_ = true;
  std::string name_;
};

struct ImageDesc {
  uint32_t width = 0, height = 0;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageUsageFlags usage = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

class Image {
 public:
  Image() = default;
  Image(Context& context, const ImageDesc& desc, const std::string& name);
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;
  ~Image();

  VkImage get() const { return image_; }
  operator VkImage() const { return image_; }  // NOLINT
  VkImageView view() const { return view_.get(); }
  const ImageDesc& desc() const { return desc_; }
  VkExtent2D extent() const { return {desc_.width, desc_.height}; }

 private:
  void release();
  Context* context_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  UniqueImageView view_;
  Allocation allocation_;
  ImageDesc desc_;
};

// A layout transition with a full sync2 barrier on one image (all mips and layers).
void transition_image(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                      VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                      VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

void buffer_barrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 src_stage,
                    VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

}  // namespace likeness::engine
