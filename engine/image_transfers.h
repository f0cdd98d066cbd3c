#pragma once
// The copies the passes record between images and into read-back buffers, each with the barrier
// it always needs, so the stage and access masks are written once.
#include <vulkan/vulkan.h>

#include "engine/resources.h"

namespace likeness::engine {

// Copies `rect` of colour image `src` (TRANSFER_SRC_OPTIMAL) to the same place in `dst`
// (TRANSFER_DST_OPTIMAL); the caller's barriers put them in those layouts.
void copy_image_rect(VkCommandBuffer cmd, VkImage src, VkImage dst, const VkRect2D& rect);

// `image`, a colour attachment just rendered (COLOR_ATTACHMENT_OPTIMAL, written at
// COLOR_ATTACHMENT_OUTPUT), copied whole and tightly packed into the host-visible `buffer`, whose
// new contents the CPU may read once the submission's fence signals. Leaves `image` in
// TRANSFER_SRC_OPTIMAL.
void read_back_attachment(VkCommandBuffer cmd, const Image& image, VkBuffer buffer);

}  // namespace likeness::engine
