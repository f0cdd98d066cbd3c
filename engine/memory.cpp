#include "engine/memory.h"

#include <algorithm>
#include <cassert>

#include "engine/context.h"
#include "engine/vk_check.h"

namespace likeness::engine {

Allocator::Allocator(Context& context) : context_(context) {
  vkGetPhysicalDeviceMemoryProperties(context.physical_device(), &memory_properties_);
}

Allocator::~Allocator() {
  for (auto& block : blocks_) {
    assert(block.live == 0 && "a buffer or image outlived the allocator");
    if (block.memory) vkFreeMemory(context_.device(), block.memory, nullptr);
  }
}

int Allocator::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_properties_.memoryTypes[i].propertyFlags & flags) == flags)
      return static_cast<int>(i);
  return -1;
}

bool Allocator::try_place(Block& block, const VkMemoryRequirements& req, VkDeviceSize& offset) {
  for (size_t i = 0; i < block.free_ranges.size(); ++i) {
    Range& range = block.free_ranges[i];
    const VkDeviceSize aligned = (range.offset + req.alignment - 1) / req.alignment * req.alignment;
    const VkDeviceSize end = range.offset + range.size;
    if (aligned + req.size > end) continue;
    offset = aligned;
    // Split the range into what stays free before and after the placed allocation.
    const Range before{range.offset, aligned - range.offset};
    const Range after{aligned + req.size, end - (aligned + req.size)};
    block.free_ranges.erase(block.free_ranges.begin() + static_cast<std::ptrdiff_t>(i));
    auto at = block.free_ranges.begin() + static_cast<std::ptrdiff_t>(i);
    if (after.size) at = block.free_ranges.insert(at, after);
    if (before.size) block.free_ranges.insert(at, before);
    return true;
  }
  return false;
}

uint32_t Allocator::new_block(uint32_t memory_type, VkDeviceSize size, ResourceKind kind) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = size;
  info.memoryTypeIndex = memory_type;
  Block block;
  const VkResult result = vkAllocateMemory(context_.device(), &info, nullptr, &block.memory);
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw VulkanError("out of GPU memory allocating " + std::to_string(size >> 20) + " MiB", result);
  VK_CHECK(result);
  block.size = size;
  block.memory_type = memory_type;
  block.kind = kind;
  block.free_ranges.push_back({0, size});
  if (memory_properties_.memoryTypes[memory_type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
    VK_CHECK(vkMapMemory(context_.device(), block.memory, 0, VK_WHOLE_SIZE, 0, &block.mapped));
  context_.set_name(block.memory, VK_OBJECT_TYPE_DEVICE_MEMORY,
                    "allocator_block_" + std::to_string(blocks_.size()));
  // Reuse an emptied slot so block indices stay stable for live allocations.
  for (uint32_t i = 0; i < blocks_.size(); ++i)
    if (!blocks_[i].memory) {
      blocks_[i] = std::move(block);
      return i;
    }
  blocks_.push_back(std::move(block));
  return static_cast<uint32_t>(blocks_.size() - 1);
}

Allocation Allocator::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags required,
                               VkMemoryPropertyFlags preferred, ResourceKind kind) {
  std::lock_guard lock(mutex_);
  int type = find_memory_type(req.memoryTypeBits, required | preferred);
  if (type < 0) type = find_memory_type(req.memoryTypeBits, required);
  if (type < 0) throw VulkanError("no Vulkan memory type fits the request");
  const auto memory_type = static_cast<uint32_t>(type);

  VkDeviceSize offset = 0;
  uint32_t index = UINT32_MAX;
  for (uint32_t i = 0; i < blocks_.size() && index == UINT32_MAX; ++i) {
    Block& b = blocks_[i];
    if (b.memory && b.memory_type == memory_type && b.kind == kind && try_place(b, req, offset)) index = i;
  }
  if (index == UINT32_MAX) {
    index = new_block(memory_type, std::max(kBlockSize, req.size), kind);
    const bool placed = try_place(blocks_[index], req, offset);
    assert(placed);
    (void)placed;
  }
  Block& block = blocks_[index];
  ++block.live;
  Allocation a;
  a.memory = block.memory;
  a.offset = offset;
  a.size = req.size;
  a.block = index;
  a.mapped = block.mapped ? static_cast<char*>(block.mapped) + offset : nullptr;
  return a;
}

void Allocator::free(const Allocation& allocation) {
  if (!allocation) return;
  std::lock_guard lock(mutex_);
  assert(allocation.block < blocks_.size());
  Block& block = blocks_[allocation.block];
  auto& ranges = block.free_ranges;
  auto it = std::lower_bound(ranges.begin(), ranges.end(), allocation.offset,
                             [](const Range& r, VkDeviceSize offset) { return r.offset < offset; });
  it = ranges.insert(it, Range{allocation.offset, allocation.size});
  // Merge with the following and the preceding free range.
  if (auto next = it + 1; next != ranges.end() && it->offset + it->size == next->offset) {
    it->size += next->size;
    ranges.erase(next);
  }
  if (it != ranges.begin()) {
    auto prev = it - 1;
    if (prev->offset + prev->size == it->offset) {
      prev->size += it->size;
      ranges.erase(it);
    }
  }
  if (--block.live == 0) {
    // Give an empty block back to the driver, so a long-running kiosk does not hoard memory.
    vkFreeMemory(context_.device(), block.memory, nullptr);
    block = Block{};
  }
}

AllocatorStats Allocator::stats() const {
  std::lock_guard lock(mutex_);
  AllocatorStats s;
  for (const auto& b : blocks_) {
    if (!b.memory) continue;
    ++s.blocks;
    s.reserved += b.size;
    VkDeviceSize free = 0;
    for (const auto& r : b.free_ranges) free += r.size;
    s.used += b.size - free;
    s.live_allocations += b.live;
  }
  return s;
}

}  // namespace likeness::engine
