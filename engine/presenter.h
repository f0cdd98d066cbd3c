#pragma once
// The presenter seam: the engine renders into images it owns; a Presenter hands the finished
// image on. OffscreenPresenter (here) reads it back to the CPU for files and tests; the window
// swapchain presenter lives in kiosk/, so engine/ never includes a window system.
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace likeness::engine {

struct FrameContext;
class Image;

class Presenter {
 public:
  virtual ~Presenter() = default;
  // Before recording. False: skip this frame (e.g. a swapchain being rebuilt after resize).
  virtual bool begin_frame(FrameContext& frame) = 0;
  // Records the hand-off of `rendered` (COLOR_ATTACHMENT_OPTIMAL, written at the colour output
  // stage) into frame.cmd.
  virtual void record_handoff(FrameContext& frame, const Image& rendered) = 0;
  // Semaphores the frame's submission waits on and signals.
  virtual std::vector<VkSemaphoreSubmitInfo> submit_waits(const FrameContext& frame) const = 0;
  virtual std::vector<VkSemaphoreSubmitInfo> submit_signals(const FrameContext& frame) const = 0;
  // After the submission (queue the present, note the readback).
  virtual void end_frame(FrameContext& frame) = 0;
};

}  // namespace likeness::engine
