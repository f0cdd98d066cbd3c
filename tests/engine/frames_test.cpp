// Deferred destruction: an object retired in frame n lives until that frame's fence has passed,
// which FrameRing observes when it begins frame n + kFramesInFlight in the same slot.
#include <memory>

#include <gtest/gtest.h>

#include "engine/frames.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

using test::VulkanTest;

struct DestructionFlag {
  std::shared_ptr<bool> destroyed;
  explicit DestructionFlag(std::shared_ptr<bool> flag) : destroyed(std::move(flag)) {}
  DestructionFlag(DestructionFlag&&) = default;
  ~DestructionFlag() {
    if (destroyed) *destroyed = true;
  }
};

TEST_F(VulkanTest, RetiredObjectsLiveUntilTheirFrameCompletes) {
  engine::FrameRing frames(context());
  auto destroyed = std::make_shared<bool>(false);
  frames.begin();
  frames.retire(DestructionFlag(destroyed));
  EXPECT_FALSE(*destroyed) << "retire() must not destroy on the spot";
  frames.submit();
  for (uint32_t i = 1; i < engine::FrameRing::kFramesInFlight; ++i) {
    frames.begin();
    EXPECT_FALSE(*destroyed) << "destroyed while another slot was being begun";
    frames.submit();
  }
  frames.begin();  // same slot as the retiring frame: its fence has been waited for
  EXPECT_TRUE(*destroyed);
  frames.submit();
}

TEST_F(VulkanTest, DrainDestroysEverything) {
  auto destroyed = std::make_shared<bool>(false);
  {
    engine::FrameRing frames(context());
    frames.begin();
    frames.retire(DestructionFlag(destroyed));
    frames.submit();
    frames.drain();
    EXPECT_TRUE(*destroyed);
  }
}

TEST_F(VulkanTest, FrameNumbersAndSlotsAdvance) {
  engine::FrameRing frames(context());
  for (uint64_t n = 0; n < 5; ++n) {
    auto& frame = frames.begin();
    EXPECT_EQ(frame.number, n);
    EXPECT_EQ(frame.slot, n % engine::FrameRing::kFramesInFlight);
    frames.submit();
  }
}

}  // namespace
}  // namespace likeness
