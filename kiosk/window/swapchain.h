#pragma once
// One generation of the window's swapchain: the VkSwapchainKHR, its images and a
// present-ready semaphore per image. A resize builds a new generation from the old one and
// retires the old one whole to the frame ring, so nothing a frame in flight uses is destroyed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/handles.h"

namespace likeness::engine {
class Context;
}

namespace likeness::window {

using UniqueSwapchain = engine::DeviceHandle<VkSwapchainKHR, vkDestroySwapchainKHR>;

enum class PresentMode {
  Fifo,       // vsync; always available
  Mailbox,    // latest frame at vblank, no tearing, GPU never blocks
  Immediate,  // no vsync (benchmarks); may tear
};

struct Swapchain {
  UniqueSwapchain handle;
  VkSurfaceFormatKHR format{};
  VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;
  VkExtent2D extent{};
  VkImageUsageFlags usage = 0;
  std::vector<VkImage> images;  // owned by the swapchain
  // Signalled by the frame that draws image i and waited on by its present. One per image, not
  // per frame in flight: a present's wait is only known to be finished once its image comes
  // back from vkAcquireNextImageKHR, so only then may its semaphore be signalled again.
  std::vector<engine::UniqueSemaphore> present_ready;
  uint32_t generation = 0;
};

// Builds a swapchain for the context's surface: B8G8R8A8_UNORM/SRGB_NONLINEAR when offered,
// the wanted present mode when offered (else FIFO), images usable as colour attachment,
// transfer destination and (when offered) transfer source. `window_size` is used where the
// surface leaves the extent to the application. std::nullopt when the surface has no area
// (minimised window): nothing is created and `old` stays usable. Throws likeness::Error when
// the surface offers nothing the presenter can blit into.
std::optional<Swapchain> create_swapchain(engine::Context& context, VkExtent2D window_size, PresentMode wanted,
                                          VkSwapchainKHR old, uint32_t generation);

const char* present_mode_name(VkPresentModeKHR mode);

}  // namespace likeness::window
