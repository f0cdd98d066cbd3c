#pragma once
// Beginning a dynamic rendering the way every pass here does: attachments in their attachment
// layouts, the viewport over the whole target and the scissor at the rendered rectangle (the
// passes that draw only the face's rectangle keep the same clip-from-model as a full frame).
#include <span>

#include <vulkan/vulkan.h>

namespace likeness::engine {

// A colour attachment in COLOR_ATTACHMENT_OPTIMAL, stored; `clear` matters for LOAD_OP_CLEAR only.
VkRenderingAttachmentInfo color_attachment(VkImageView view, VkAttachmentLoadOp load, VkClearColorValue clear = {});

// A multisampled colour attachment, cleared to `clear` and averaged into `resolved` (both in
// COLOR_ATTACHMENT_OPTIMAL); the samples themselves are not stored, only the resolve is read.
VkRenderingAttachmentInfo resolving_color_attachment(VkImageView samples, VkImageView resolved,
                                                     VkClearColorValue clear);

// A depth attachment in DEPTH_ATTACHMENT_OPTIMAL, cleared to the far plane (1) and not stored:
// no pass reads depth after its own rendering.
VkRenderingAttachmentInfo cleared_depth_attachment(VkImageView view);

// Begins rendering `area` of a target of size `extent` into `colors` (and `depth` when given),
// and sets the viewport to the whole target and the scissor to `area`.
void begin_rendering(VkCommandBuffer cmd, VkExtent2D extent, const VkRect2D& area,
                     std::span<const VkRenderingAttachmentInfo> colors, const VkRenderingAttachmentInfo* depth);

// The common case: one colour attachment (color_attachment(view, load, clear)), no depth.
void begin_color_rendering(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent, const VkRect2D& area,
                           VkAttachmentLoadOp load, VkClearColorValue clear = {});

}  // namespace likeness::engine
