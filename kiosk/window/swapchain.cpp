#include "kiosk/window/swapchain.h"

#include <algorithm>
#include <string>

#include "avatar/common/error.h"
#include "engine/context.h"
#include "engine/vk_check.h"

namespace likeness::window {
namespace {

bool can_blit_into(VkPhysicalDevice gpu, VkFormat format) {
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(gpu, format, &props);
  return (props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT) != 0;
}

VkSurfaceFormatKHR choose_format(VkPhysicalDevice gpu, VkSurfaceKHR surface) {
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(count);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface, &count, formats.data()));
  // UNORM first: the renderer's output holds display-ready values, and a blit into an _SRGB
  // image would encode them a second time (a washed-out face).
  for (const VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
    for (const auto& f : formats)
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR && can_blit_into(gpu, f.format))
        return f;
  for (const auto& f : formats)
    if (can_blit_into(gpu, f.format)) return f;  // colours may be off, but the kiosk shows something
  throw Error("the window surface offers " + std::to_string(formats.size()) +
              " formats and the device can blit into none of them");
}

VkPresentModeKHR choose_present_mode(VkPhysicalDevice gpu, VkSurfaceKHR surface, PresentMode wanted) {
  if (wanted == PresentMode::Fifo) return VK_PRESENT_MODE_FIFO_KHR;
  uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, surface, &count, modes.data()));
  const VkPresentModeKHR mode = wanted == PresentMode::Mailbox ? VK_PRESENT_MODE_MAILBOX_KHR
                                                               : VK_PRESENT_MODE_IMMEDIATE_KHR;
  return std::find(modes.begin(), modes.end(), mode) != modes.end() ? mode : VK_PRESENT_MODE_FIFO_KHR;
}

VkCompositeAlphaFlagBitsKHR choose_composite_alpha(VkCompositeAlphaFlagsKHR supported) {
  // Opaque: the face's alpha is not meant to show the desktop through.
  for (const auto bit : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                         VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
    if (supported & bit) return bit;
  return VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
}

}  // namespace

const char* present_mode_name(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_FIFO_KHR: return "FIFO";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "FIFO_RELAXED";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "MAILBOX";
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "IMMEDIATE";
    default: return "other";
  }
}

std::optional<Swapchain> create_swapchain(engine::Context& context, VkExtent2D window_size, PresentMode wanted,
                                          VkSwapchainKHR old, uint32_t generation) {
  const VkPhysicalDevice gpu = context.physical_device();
  const VkSurfaceKHR surface = context.surface();
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface, &caps));

  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {  // the surface takes its size from the swapchain
    extent.width = std::clamp(window_size.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(window_size.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0 || caps.maxImageExtent.width == 0) return std::nullopt;

  const VkImageUsageFlags required = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if ((caps.supportedUsageFlags & required) != required)
    throw Error("the window surface's images cannot be colour attachments and transfer destinations");
  // Transfer source lets tests read back exactly what was presented; optional for the kiosk.
  const VkImageUsageFlags usage = required | (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);

  Swapchain result;
  result.format = choose_format(gpu, surface);
  result.present_mode = choose_present_mode(gpu, surface, wanted);
  result.extent = extent;
  result.usage = usage;
  result.generation = generation;

  // One more than the minimum, so that acquiring never waits for the presentation engine to
  // let go of the image it is scanning out while another waits in the queue.
  uint32_t image_count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) image_count = std::min(image_count, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface;
  info.minImageCount = image_count;
  info.imageFormat = result.format.format;
  info.imageColorSpace = result.format.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;  // one queue renders and presents
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = choose_composite_alpha(caps.supportedCompositeAlpha);
  info.presentMode = result.present_mode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  const VkDevice device = context.device();
  VkSwapchainKHR handle = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSwapchainKHR(device, &info, nullptr, &handle));
  result.handle = UniqueSwapchain(device, handle);
  const std::string suffix = "_gen" + std::to_string(generation);
  context.set_name(handle, VK_OBJECT_TYPE_SWAPCHAIN_KHR, "swapchain" + suffix);

  uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(device, handle, &count, nullptr));
  result.images.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(device, handle, &count, result.images.data()));
  for (uint32_t i = 0; i < count; ++i) {
    const std::string name = "image" + std::to_string(i) + suffix;
    context.set_name(result.images[i], VK_OBJECT_TYPE_IMAGE, "swapchain_" + name);
    VkSemaphoreCreateInfo sem_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore semaphore;
    VK_CHECK(vkCreateSemaphore(device, &sem_info, nullptr, &semaphore));
    result.present_ready.emplace_back(device, semaphore);
    context.set_name(semaphore, VK_OBJECT_TYPE_SEMAPHORE, "present_ready_" + name);
  }
  return result;
}

}  // namespace likeness::window
