#pragma once
// The Vulkan context: instance, validation messenger, the chosen physical device, the logical
// device with one graphics+compute queue, and the engine's memory allocator.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace likeness::engine {

class Allocator;

enum class Validation {
  Off,
  IfAvailable,  // debug builds: on when the Khronos layer is installed
  Required,     // tests: a missing layer is an error
};

// Debug builds validate when the layer is installed; release builds do not (LIKENESS_VALIDATION=1
// turns it on there too).
Validation default_validation();

struct ContextOptions {
  Validation validation = default_validation();
  // Device choice: "" = best (discrete > integrated > virtual > CPU); otherwise an index into
  // the enumeration or a case-insensitive substring of the device name. The environment
  // variable LIKENESS_DEVICE overrides this when set.
  std::string device_selector;
  // For windowed use (kiosk/): extra instance extensions, and a callback that makes the surface
  // once the instance exists, so that device selection can require present support. The engine
  // itself never includes a window system.
  std::vector<std::string> instance_extensions;
  std::function<VkSurfaceKHR(VkInstance)> make_surface;
  bool print_validation_messages = true;
};

struct DeviceInfo {
  std::string name;
  std::string driver_name;
  std::string driver_info;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t api_version = 0;
  uint32_t vendor_id = 0;
  VkSampleCountFlags color_depth_sample_counts = VK_SAMPLE_COUNT_1_BIT;

  bool is_llvmpipe() const;
  std::string api_version_string() const;
  std::string type_name() const;
};

class Context {
 public:
  // Throws VulkanError when there is no usable Vulkan 1.3 device (the message names the cause:
  // no loader/ICD, no device with the needed features, selector matched nothing).
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  VkSurfaceKHR surface() const { return surface_; }
  const DeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceLimits& limits() const { return limits_; }
  Allocator& allocator() { return *allocator_; }
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

  // Validation messages of severity error seen so far (tests assert this stays 0).
  uint64_t validation_errors() const { return validation_errors_.load(); }
  uint64_t validation_warnings() const { return validation_warnings_.load(); }

  // Names an object for validation messages and debuggers (no-op without debug utils).
  void set_name(VkObjectType type, uint64_t handle, const std::string& name) const;
  template <typename T>
  void set_name(T handle, VkObjectType type, const std::string& name) const {
    set_name(type, reinterpret_cast<uint64_t>(handle), name);
  }

  // Waits for the device to go idle. Only for shutdown, reload and resize: never per frame.
  void wait_idle() const;

  // Called by the messenger callback.
  void on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* text);

 private:
  void create_instance(const ContextOptions& options);
  void select_device(const ContextOptions& options);
  void create_device();
  void destroy();

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  DeviceInfo info_;
  VkPhysicalDeviceLimits limits_{};
  bool debug_utils_ = false;
  bool print_messages_ = true;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
  std::unique_ptr<Allocator> allocator_;
  std::atomic<uint64_t> validation_errors_{0};
  std::atomic<uint64_t> validation_warnings_{0};
};

// Names of the physical devices the loader reports, for `likeness info` and error messages.
std::vector<std::string> list_device_names();

}  // namespace likeness::engine
