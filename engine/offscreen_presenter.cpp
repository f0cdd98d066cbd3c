#include "engine/offscreen_presenter.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/vk_check.h"

namespace likeness::engine {

OffscreenPresenter::OffscreenPresenter(Context& context, FrameRing& frames, bool read_back)
    : context_(context), frames_(frames), read_back_(read_back) {}

bool OffscreenPresenter::begin_frame(FrameContext&) { return true; }

void OffscreenPresenter::record_handoff(FrameContext& frame, const Image& rendered) {
  const VkExtent2D extent = rendered.extent();
  Slot& slot = slots_[frame.slot];
  slot.frame_number = frame.number;
  slot.width = extent.width;
  slot.height = extent.height;
  if (!read_back_) return;  // benchmarks of the render alone
  const VkDeviceSize size = VkDeviceSize(extent.width) * extent.height * 4;
  if (slot.buffer.size() != size) {
    // The slot's previous buffer was last used by the frame whose fence begin() just waited for.
    slot.buffer = Buffer(context_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback,
                         "readback_frame" + std::to_string(frame.slot));
  }
  transition_image(frame.cmd, rendered, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                   VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(frame.cmd, rendered, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, slot.buffer, 1, &region);
  // Make the transfer's writes available to the host once the fence signals.
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(frame.cmd, &dep);
}

Pixels OffscreenPresenter::read(const FrameContext& frame) {
  Slot& slot = slots_[frame.slot];
  if (!read_back_ || slot.frame_number != frame.number)
    throw std::logic_error("frame " + std::to_string(frame.number) + " was not read back in this slot");
  frames_.wait(frame);
  slot.buffer.invalidate_for_read();
  Pixels pixels;
  pixels.width = slot.width;
  pixels.height = slot.height;
  pixels.rgba.resize(size_t(slot.width) * slot.height * 4);
  std::memcpy(pixels.rgba.data(), slot.buffer.mapped(), pixels.rgba.size());
  return pixels;
}

}  // namespace likeness::engine
