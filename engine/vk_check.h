#pragma once
// Two of the engine's three kinds of failure (see docs/architecture.md):
//  - VK_CHECK: a Vulkan call that must not fail. Always on (release too); throws VulkanError
//    carrying the call, file:line and the VkResult's name, so a user report says what broke.
//  - VulkanError thrown directly: an expected outcome the caller handles (no device, no ICD).
// Bugs are asserts.
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace likeness::engine {

class VulkanError : public std::runtime_error {
 public:
  explicit VulkanError(const std::string& message, VkResult result = VK_ERROR_UNKNOWN)
      : std::runtime_error(message), result_(result) {}
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

const char* vk_result_name(VkResult result);

[[noreturn]] void throw_vk_failure(const char* call, VkResult result, const char* file, int line);

}  // namespace likeness::engine

#define VK_CHECK(call)                                                                     \
  do {                                                                                     \
    const VkResult vk_check_result_ = (call);                                              \
    if (vk_check_result_ < 0)                                                              \
      ::likeness::engine::throw_vk_failure(#call, vk_check_result_, __FILE__, __LINE__);   \
  } while (false)
