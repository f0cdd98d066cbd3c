#pragma once
// The engine's own device-memory allocator (Debian ships no VMA): large blocks per memory type,
// sub-allocated first-fit with neighbour merging on free. Linear (buffers) and optimal-tiling
// (images) resources live in separate blocks, so bufferImageGranularity never applies.
#include <cstdint>
#include <mutex>
#include <vector>

#include <vulkan/vulkan.h>

namespace likeness::engine {

class Context;

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible memory stays mapped for the allocation's life
  uint32_t block = UINT32_MAX;

  explicit operator bool() const { return memory != VK_NULL_HANDLE; }
};

enum class ResourceKind { Linear, Optimal };

struct AllocatorStats {
  uint32_t blocks = 0;
  VkDeviceSize reserved = 0;
  VkDeviceSize used = 0;
  uint32_t live_allocations = 0;
};

class Allocator {
 public:
  static constexpr VkDeviceSize kBlockSize = 64ull << 20;

  explicit Allocator(Context& context);
  ~Allocator();
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;

  // `required` must hold; `preferred` is tried first (e.g. DEVICE_LOCAL for staging-fed data).
  Allocation allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                      VkMemoryPropertyFlags preferred, ResourceKind kind);
  void free(const Allocation& allocation);
  AllocatorStats stats() const;

 private:
  struct Range {
    VkDeviceSize offset, size;
  };
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    uint32_t memory_type = 0;
    ResourceKind kind = ResourceKind::Linear;
    void* mapped = nullptr;
    std::vector<Range> free_ranges;  // sorted by offset, never adjacent
    uint32_t live = 0;
  };

  int find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  bool try_place(Block& block, const VkMemoryRequirements& req, VkDeviceSize& offset);
  uint32_t new_block(uint32_t memory_type, VkDeviceSize size, ResourceKind kind);

  Context& context_;
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  std::vector<Block> blocks_;
  mutable std::mutex mutex_;
};

}  // namespace likeness::engine
