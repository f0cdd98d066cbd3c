#include "kiosk/window/swapchain_presenter.h"

#include <cassert>
#include <cstring>
#include <stdexcept>
#include <string>

#include "avatar/common/error.h"
#include "engine/context.h"
#include "engine/vk_check.h"
#include "kiosk/window/glfw_window.h"
#include "kiosk/window/letterbox.h"

namespace likeness::window {
namespace {

// Only the transfers into the swapchain image wait for the acquire, so the renderer's compute
// and draw overlap with the presentation engine letting go of the image. The first barrier on
// the image starts from the same stage, which chains its layout transition after the wait.
constexpr VkPipelineStageFlags2 kAcquireWaitStage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;

bool is_bgra(VkFormat format) {
  return format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
}
bool is_rgba(VkFormat format) {
  return format == VK_FORMAT_R8G8B8A8_UNORM || format == VK_FORMAT_R8G8B8A8_SRGB;
}

}  // namespace

SwapchainPresenter::SwapchainPresenter(engine::Context& context, engine::FrameRing& frames, GlfwWindow& window,
                                       const PresenterOptions& options)
    : context_(context), frames_(frames), window_(window), options_(options) {
  if (!context.surface())
    throw std::logic_error("SwapchainPresenter needs a Context made with GlfwWindow::context_options()");
  window_.take_resized();  // the size the first swapchain is built for is already current
  rebuild();
}

SwapchainPresenter::~SwapchainPresenter() {
  try {
    // Shutdown is one of the few places that may wait for the whole device: presents queued
    // by the last frames must finish before their swapchain goes.
    context_.wait_idle();
  } catch (...) {
    // Device lost: nothing left to wait for.
  }
}

bool SwapchainPresenter::rebuild() {
  const VkSwapchainKHR old = swapchain_ ? swapchain_->handle.get() : VK_NULL_HANDLE;
  std::optional<Swapchain> next =
      create_swapchain(context_, window_.framebuffer_size(), options_.present_mode, old, generation_);
  if (!next) return false;
  // The frame being recorded now is the first that cannot touch the old swapchain; once its
  // fence passes, no frame uses the old images or their semaphores.
  if (swapchain_) frames_.retire(std::move(*swapchain_));
  swapchain_ = std::move(next);
  ++generation_;
  rebuild_needed_ = false;
  return true;
}

bool SwapchainPresenter::begin_frame(engine::FrameContext& frame) {
  image_index_.reset();
  if (window_.take_resized()) rebuild_needed_ = true;
  const VkExtent2D size = window_.framebuffer_size();
  if (size.width == 0 || size.height == 0) return false;  // minimised: skip until it has a size
  if ((!swapchain_ || rebuild_needed_) && !rebuild()) return false;

  uint32_t index = 0;
  const VkResult result = vkAcquireNextImageKHR(context_.device(), swapchain_->handle, UINT64_MAX, frame.acquired,
                                                VK_NULL_HANDLE, &index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) {
    // Nothing was acquired and the semaphore stays unsignalled; the next frame uses the new one.
    rebuild_needed_ = true;
    rebuild();
    return false;
  }
  if (result == VK_SUBOPTIMAL_KHR)
    rebuild_needed_ = true;  // the image is ours and the semaphore will signal: present it, rebuild after
  else
    VK_CHECK(result);
  image_index_ = index;
  acquired_for_frame_ = frame.number;
  return true;
}

void SwapchainPresenter::record_handoff(engine::FrameContext& frame, const engine::Image& rendered) {
  assert(image_index_ && acquired_for_frame_ == frame.number && "record_handoff without a successful begin_frame");
  const VkCommandBuffer cmd = frame.cmd;
  const VkImage target = swapchain_->images[*image_index_];
  const VkExtent2D source = rendered.extent();
  const VkExtent2D extent = swapchain_->extent;
  const FitRect rect = fit_inside(source, extent);
  const VkImageSubresourceRange whole{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};

  engine::transition_image(cmd, rendered, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
  // UNDEFINED: the previous contents are overwritten entirely (clear and/or a covering blit).
  engine::transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kAcquireWaitStage, VK_ACCESS_2_NONE,
                           VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT);
  if (!covers(rect, extent)) {
    // Bars only when the shapes differ; a full-cover blit makes the clear redundant.
    vkCmdClearColorImage(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &options_.letterbox, 1, &whole);
    engine::transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT);
  }
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.srcOffsets[1] = {static_cast<int32_t>(source.width), static_cast<int32_t>(source.height), 1};
  region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstOffsets[0] = {rect.x0, rect.y0, 0};
  region.dstOffsets[1] = {rect.x1, rect.y1, 1};
  // Linear: a scaled face should be filtered; at 1:1 it samples texel centres, an exact copy.
  vkCmdBlitImage(cmd, rendered, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 1, &region, VK_FILTER_LINEAR);

  VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  VkPipelineStageFlags2 last_stage = VK_PIPELINE_STAGE_2_BLIT_BIT;
  VkAccessFlags2 last_access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  if (capture_requested_) {
    record_capture(frame, target);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    last_stage = VK_PIPELINE_STAGE_2_COPY_BIT;
    last_access = VK_ACCESS_2_NONE;  // a read: nothing to make available
  }
  // The semaphore signal (ALL_COMMANDS) orders the present after this transition.
  engine::transition_image(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                           last_stage, last_access, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE);
}

std::vector<VkSemaphoreSubmitInfo> SwapchainPresenter::submit_waits(const engine::FrameContext& frame) const {
  if (!image_index_ || acquired_for_frame_ != frame.number) return {};
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = frame.acquired;
  wait.stageMask = kAcquireWaitStage;
  return {wait};
}

std::vector<VkSemaphoreSubmitInfo> SwapchainPresenter::submit_signals(const engine::FrameContext& frame) const {
  if (!image_index_ || acquired_for_frame_ != frame.number) return {};
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = swapchain_->present_ready[*image_index_];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  return {signal};
}

void SwapchainPresenter::end_frame(engine::FrameContext& frame) {
  if (!image_index_ || acquired_for_frame_ != frame.number) return;
  const uint32_t index = *image_index_;
  image_index_.reset();
  const VkSemaphore wait = swapchain_->present_ready[index];
  const VkSwapchainKHR swapchain = swapchain_->handle.get();
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain;
  info.pImageIndices = &index;
  const VkResult result = vkQueuePresentKHR(context_.queue(), &info);
  // Out of date or suboptimal: the window changed under us. Rebuild before the next acquire,
  // so that the retire lands on a frame that never touches the old swapchain.
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR)
    rebuild_needed_ = true;
  else
    VK_CHECK(result);
  ++frames_presented_;
}

void SwapchainPresenter::capture_next_frame() {
  if (swapchain_ && !(swapchain_->usage & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
    throw Error("this window surface's images cannot be read back (no transfer-source usage)");
  capture_requested_ = true;
}

void SwapchainPresenter::record_capture(engine::FrameContext& frame, VkImage image) {
  capture_requested_ = false;
  if (!(swapchain_->usage & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
    throw Error("this window surface's images cannot be read back (no transfer-source usage)");
  CaptureSlot& slot = captures_[frame.slot];
  const VkExtent2D extent = swapchain_->extent;
  const VkDeviceSize size = VkDeviceSize(extent.width) * extent.height * 4;
  if (slot.buffer.size() != size)  // the slot's last frame finished before begin() returned
    slot.buffer = engine::Buffer(context_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryUse::Readback,
                                 "swapchain_capture_frame" + std::to_string(frame.slot));
  slot.extent = extent;
  slot.format = swapchain_->format.format;
  slot.frame_number = frame.number;

  engine::transition_image(frame.cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(frame.cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, slot.buffer, 1, &region);
  engine::buffer_barrier(frame.cmd, slot.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

engine::Pixels SwapchainPresenter::read_capture(const engine::FrameContext& frame) {
  CaptureSlot& slot = captures_[frame.slot];
  if (slot.frame_number != frame.number)
    throw std::logic_error("frame " + std::to_string(frame.number) + " was not captured (or its slot was reused)");
  if (frames_.frames_begun() > frame.number + engine::FrameRing::kFramesInFlight)
    throw std::logic_error("frame " + std::to_string(frame.number) + " is too old to read: its slot was reused");
  if (!is_bgra(slot.format) && !is_rgba(slot.format))
    throw Error("capture reads 8-bit RGBA or BGRA swapchains only (format " + std::to_string(slot.format) + ")");
  frames_.wait(frame);
  slot.buffer.invalidate_for_read();
  engine::Pixels pixels;
  pixels.width = slot.extent.width;
  pixels.height = slot.extent.height;
  pixels.rgba.resize(size_t(pixels.width) * pixels.height * 4);
  std::memcpy(pixels.rgba.data(), slot.buffer.mapped(), pixels.rgba.size());
  if (is_bgra(slot.format))
    for (size_t i = 0; i < pixels.rgba.size(); i += 4) std::swap(pixels.rgba[i], pixels.rgba[i + 2]);
  return pixels;
}

}  // namespace likeness::window
