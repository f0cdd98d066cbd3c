#include "engine/rendering_begin.h"

namespace likeness::engine {

VkRenderingAttachmentInfo color_attachment(VkImageView view, VkAttachmentLoadOp load, VkClearColorValue clear) {
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = load;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = clear;
  return color;
}

VkRenderingAttachmentInfo resolving_color_attachment(VkImageView samples, VkImageView resolved,
                                                     VkClearColorValue clear) {
  VkRenderingAttachmentInfo color = color_attachment(samples, VK_ATTACHMENT_LOAD_OP_CLEAR, clear);
  color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
  color.resolveImageView = resolved;
  color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  return color;
}

VkRenderingAttachmentInfo cleared_depth_attachment(VkImageView view) {
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  return depth;
}

void begin_rendering(VkCommandBuffer cmd, VkExtent2D extent, const VkRect2D& area,
                     std::span<const VkRenderingAttachmentInfo> colors, const VkRenderingAttachmentInfo* depth) {
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = area;
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = uint32_t(colors.size());
  rendering.pColorAttachments = colors.data();
  rendering.pDepthAttachment = depth;
  vkCmdBeginRendering(cmd, &rendering);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &area);
}

void begin_color_rendering(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent, const VkRect2D& area,
                           VkAttachmentLoadOp load, VkClearColorValue clear) {
  const VkRenderingAttachmentInfo color = color_attachment(view, load, clear);
  begin_rendering(cmd, extent, area, {&color, 1}, nullptr);
}

}  // namespace likeness::engine
