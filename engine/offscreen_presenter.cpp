#include "engine/offscreen_presenter.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/context.h"
#include "engine/image_transfers.h"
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
  read_back_attachment(frame.cmd, rendered, slot.buffer);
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
