#include "engine/frames.h"

#include <cassert>
#include <string>

#include "engine/context.h"
#include "engine/vk_check.h"

namespace likeness::engine {

FrameRing::FrameRing(Context& context) : context_(context) {
  const VkDevice device = context.device();
  for (uint32_t i = 0; i < kFramesInFlight; ++i) {
    Slot& slot = slots_[i];
    const std::string suffix = "_frame" + std::to_string(i);
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pool_info.queueFamilyIndex = context.queue_family();
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool));
    slot.pool = UniqueCommandPool(device, pool);
    context.set_name(pool, VK_OBJECT_TYPE_COMMAND_POOL, "command_pool" + suffix);

    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &slot.frame.cmd));
    context.set_name(slot.frame.cmd, VK_OBJECT_TYPE_COMMAND_BUFFER, "commands" + suffix);

    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    VkFence fence;
    VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &fence));
    slot.fence = UniqueFence(device, fence);
    context.set_name(fence, VK_OBJECT_TYPE_FENCE, "fence" + suffix);

    VkSemaphoreCreateInfo sem_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore acquired;
    VK_CHECK(vkCreateSemaphore(device, &sem_info, nullptr, &acquired));
    slot.acquired = UniqueSemaphore(device, acquired);
    context.set_name(acquired, VK_OBJECT_TYPE_SEMAPHORE, "acquired" + suffix);

    slot.frame.slot = i;
    slot.frame.fence = fence;
    slot.frame.acquired = acquired;
  }
}

FrameRing::~FrameRing() {
  try {
    drain();
  } catch (...) {
    // Device lost at shutdown: nothing more can be waited for; the handles still get destroyed.
  }
}

FrameContext& FrameRing::begin() {
  assert(!recording_ && "begin() twice without submit()");
  current_ = static_cast<uint32_t>(frames_begun_ % kFramesInFlight);
  Slot& slot = slots_[current_];
  const VkFence fence = slot.fence.get();
  VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
  slot.retired.clear();  // the GPU is done with everything this slot's last frame touched
  VK_CHECK(vkResetCommandPool(context_.device(), slot.pool, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(slot.frame.cmd, &begin));
  slot.frame.number = frames_begun_++;
  recording_ = true;
  return slot.frame;
}

void FrameRing::submit(std::span<const VkSemaphoreSubmitInfo> waits,
                       std::span<const VkSemaphoreSubmitInfo> signals) {
  assert(recording_);
  Slot& slot = slots_[current_];
  VK_CHECK(vkEndCommandBuffer(slot.frame.cmd));
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = slot.frame.cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = static_cast<uint32_t>(waits.size());
  submit.pWaitSemaphoreInfos = waits.data();
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  submit.signalSemaphoreInfoCount = static_cast<uint32_t>(signals.size());
  submit.pSignalSemaphoreInfos = signals.data();
  const VkFence fence = slot.fence.get();
  VK_CHECK(vkResetFences(context_.device(), 1, &fence));
  VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submit, fence));
  slot.submitted = true;
  recording_ = false;
}

void FrameRing::wait(const FrameContext& frame) const {
  VK_CHECK(vkWaitForFences(context_.device(), 1, &frame.fence, VK_TRUE, UINT64_MAX));
}

void FrameRing::drain() {
  if (recording_) {
    // An exception interrupted recording: close the buffer so the pool can be reset later.
    vkEndCommandBuffer(slots_[current_].frame.cmd);
    recording_ = false;
  }
  for (auto& slot : slots_) {
    const VkFence fence = slot.fence.get();
    if (fence) VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    slot.retired.clear();
  }
}

}  // namespace likeness::engine
