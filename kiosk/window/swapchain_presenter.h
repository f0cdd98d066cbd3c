#pragma once
// Hands the renderer's image to the window: acquire a swapchain image, blit the rendered frame
// into it (scaled to fit, letterboxed), present. Resizes rebuild the swapchain between frames
// and retire the old one to the frame ring; the frame loop never waits for the whole device.
//
// Frame loop (as kiosk/app/scene.cpp, plus the skip):
//   FrameContext& frame = frames.begin();
//   if (presenter.begin_frame(frame)) {            // false: minimised or swapchain just rebuilt
//     renderer.record(frame.cmd, input);
//     presenter.record_handoff(frame, renderer.output());
//   }
//   frames.submit(presenter.submit_waits(frame), presenter.submit_signals(frame));
//   presenter.end_frame(frame);
// A skipped frame is still submitted (empty, no semaphores) so that its fence and retire list
// move on like any other.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/frames.h"
#include "engine/offscreen_presenter.h"
#include "engine/presenter.h"
#include "engine/resources.h"
#include "kiosk/window/swapchain.h"

namespace likeness::window {

class GlfwWindow;

struct PresenterOptions {
  PresentMode present_mode = PresentMode::Fifo;  // falls back to FIFO where not offered
  VkClearColorValue letterbox{{0.0f, 0.0f, 0.0f, 1.0f}};  // the bars around a fitted frame
};

class SwapchainPresenter final : public engine::Presenter {
 public:
  // The context must have been made with window.context_options(). `frames` and `window`
  // must outlive the presenter. Throws likeness::Error when the surface cannot be blitted into.
  SwapchainPresenter(engine::Context& context, engine::FrameRing& frames, GlfwWindow& window,
                     const PresenterOptions& options = {});
  ~SwapchainPresenter() override;  // shutdown: waits for the device, then destroys the swapchain
  SwapchainPresenter(const SwapchainPresenter&) = delete;
  SwapchainPresenter& operator=(const SwapchainPresenter&) = delete;

  bool begin_frame(engine::FrameContext& frame) override;
  void record_handoff(engine::FrameContext& frame, const engine::Image& rendered) override;
  std::vector<VkSemaphoreSubmitInfo> submit_waits(const engine::FrameContext& frame) const override;
  std::vector<VkSemaphoreSubmitInfo> submit_signals(const engine::FrameContext& frame) const override;
  void end_frame(engine::FrameContext& frame) override;

  // The current swapchain; extent {0, 0} before the window first has an area.
  VkExtent2D extent() const { return swapchain_ ? swapchain_->extent : VkExtent2D{0, 0}; }
  VkFormat format() const { return swapchain_ ? swapchain_->format.format : VK_FORMAT_UNDEFINED; }
  VkPresentModeKHR present_mode() const { return swapchain_ ? swapchain_->present_mode : VK_PRESENT_MODE_FIFO_KHR; }
  uint32_t swapchains_built() const { return generation_; }
  uint64_t frames_presented() const { return frames_presented_; }

  // Readback of what is presented (tests, diagnostics): the next frame that reaches
  // record_handoff also copies its swapchain image, after the blit, to host memory. Throws
  // likeness::Error when the surface's images cannot be transfer sources.
  void capture_next_frame();
  // Waits for that frame and returns its swapchain image as RGBA (rows top-down). Call before
  // FrameRing::kFramesInFlight more frames have begun.
  engine::Pixels read_capture(const engine::FrameContext& frame);

 private:
  bool rebuild();  // false: the window has no area, keep skipping
  void record_capture(engine::FrameContext& frame, VkImage image);

  struct CaptureSlot {
    engine::Buffer buffer;
    VkExtent2D extent{};
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint64_t frame_number = UINT64_MAX;
  };

  engine::Context& context_;
  engine::FrameRing& frames_;
  GlfwWindow& window_;
  PresenterOptions options_;
  std::optional<Swapchain> swapchain_;
  uint32_t generation_ = 0;
  bool rebuild_needed_ = false;
  std::optional<uint32_t> image_index_;  // acquired for the frame being recorded
  uint64_t acquired_for_frame_ = UINT64_MAX;
  uint64_t frames_presented_ = 0;
  bool capture_requested_ = false;
  std::array<CaptureSlot, engine::FrameRing::kFramesInFlight> captures_;
};

}  // namespace likeness::window
