#pragma once
// Frames in flight: each slot has its own command pool, fence and semaphores, and a list of
// objects retired while that frame was being recorded. begin() waits only for the slot's own
// fence (never for the whole device), then destroys what that frame last used.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/handles.h"

namespace likeness::engine {

class Context;

struct FrameContext {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  uint32_t slot = 0;
  uint64_t number = 0;                     // frames begun before this one
  // For a swapchain presenter to signal on acquire. (Present waits need one semaphore per
  // swapchain image, not per frame slot, so the presenter owns those.)
  VkSemaphore acquired = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
};

class FrameRing {
 public:
  static constexpr uint32_t kFramesInFlight = 2;

  explicit FrameRing(Context& context);
  ~FrameRing();  // waits for its own frames' fences, then drains every retire list
  FrameRing(const FrameRing&) = delete;
  FrameRing& operator=(const FrameRing&) = delete;

  // Waits for the slot's previous frame, destroys its retired objects, begins recording.
  FrameContext& begin();
  // Ends recording and submits with the slot's fence.
  void submit(std::span<const VkSemaphoreSubmitInfo> waits = {},
              std::span<const VkSemaphoreSubmitInfo> signals = {});
  // Keeps `object` alive until the frame being recorded now has finished on the GPU.
  template <typename T>
  void retire(T&& object) {
    slots_[current_].retired.push_back(std::make_unique<Retired<std::decay_t<T>>>(std::forward<T>(object)));
  }
  // Blocks until the given frame has finished (used by readback of that frame).
  void wait(const FrameContext& frame) const;
  // Waits for every frame in flight and destroys everything retired (shutdown, resize, reload).
  void drain();

  FrameContext& current() { return slots_[current_].frame; }
  uint64_t frames_begun() const { return frames_begun_; }

 private:
  struct RetiredBase {
    virtual ~RetiredBase() = default;
  };
  template <typename T>
  struct Retired final : RetiredBase {
    explicit Retired(T&& o) : object(std::move(o)) {}
    T object;
  };
  struct Slot {
    UniqueCommandPool pool;
    UniqueFence fence;
    UniqueSemaphore acquired;
    FrameContext frame;
    bool submitted = false;
    std::vector<std::unique_ptr<RetiredBase>> retired;
  };

  Context& context_;
  std::array<Slot, kFramesInFlight> slots_;
  uint32_t current_ = 0;
  uint64_t frames_begun_ = 0;
  bool recording_ = false;
};

}  // namespace likeness::engine
