#include <vector>

#include <gtest/gtest.h>

#include "engine/memory.h"
#include "engine/resources.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

using test::VulkanTest;

TEST_F(VulkanTest, AllocationsAreAlignedDisjointAndReturned) {
  auto& allocator = context().allocator();
  const auto before = allocator.stats();
  std::vector<engine::Allocation> allocations;
  for (VkDeviceSize i = 1; i <= 40; ++i) {
    VkMemoryRequirements req{i * 1000 + 13, VkDeviceSize(1) << (i % 9), ~0u};
    allocations.push_back(allocator.allocate(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, 0, engine::ResourceKind::Linear));
    const auto& a = allocations.back();
    EXPECT_EQ(a.offset % req.alignment, 0u) << "allocation " << i;
    ASSERT_NE(a.mapped, nullptr);
  }
  // No two allocations in the same block overlap.
  for (size_t i = 0; i < allocations.size(); ++i)
    for (size_t j = i + 1; j < allocations.size(); ++j) {
      const auto &a = allocations[i], &b = allocations[j];
      if (a.memory != b.memory) continue;
      EXPECT_TRUE(a.offset + a.size <= b.offset || b.offset + b.size <= a.offset) << i << " overlaps " << j;
    }
  // Free every other one, then the rest: ranges must merge back and the blocks be released.
  for (size_t i = 0; i < allocations.size(); i += 2) allocator.free(allocations[i]);
  for (size_t i = 1; i < allocations.size(); i += 2) allocator.free(allocations[i]);
  const auto after = allocator.stats();
  EXPECT_EQ(after.live_allocations, before.live_allocations);
  EXPECT_EQ(after.used, before.used);
}

TEST_F(VulkanTest, LargeRequestGetsItsOwnBlock) {
  engine::Buffer big(context(), engine::Allocator::kBlockSize + 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                     engine::MemoryUse::GpuOnly, "big_test_buffer");
  EXPECT_GE(context().allocator().stats().reserved, engine::Allocator::kBlockSize + 4096);
}

TEST_F(VulkanTest, MappedUploadBufferRoundTrips) {
  engine::Buffer buffer(context(), 256, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, engine::MemoryUse::Upload, "roundtrip");
  auto* bytes = static_cast<unsigned char*>(buffer.mapped());
  ASSERT_NE(bytes, nullptr);
  for (int i = 0; i < 256; ++i) bytes[i] = static_cast<unsigned char>(i);
  for (int i = 0; i < 256; ++i) ASSERT_EQ(bytes[i], i);
}

}  // namespace
}  // namespace likeness
