#include "engine/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/memory.h"
#include "engine/vk_check.h"

namespace likeness::engine {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                void* user) {
  static_cast<Context*>(user)->on_validation_message(severity, data->pMessage);
  return VK_FALSE;  // never abort the call: the counter is what fails a test
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool has_layer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool has_instance_extension(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data());
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

const char* kNoDeviceHint =
    " Is a Vulkan driver (ICD) installed? On machines without a GPU install mesa-vulkan-drivers and "
    "set VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json (./run does this).";

}  // namespace

Validation default_validation() {
#ifdef NDEBUG
  return Validation::Off;
#else
  return Validation::IfAvailable;
#endif
}

bool DeviceInfo::is_llvmpipe() const { return lower(name).find("llvmpipe") != std::string::npos; }

std::string DeviceInfo::api_version_string() const {
  return std::to_string(VK_API_VERSION_MAJOR(api_version)) + "." +
         std::to_string(VK_API_VERSION_MINOR(api_version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(api_version));
}

std::string DeviceInfo::type_name() const {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

Context::Context(const ContextOptions& options) : print_messages_(options.print_validation_messages) {
  try {
    create_instance(options);
    if (options.make_surface) surface_ = options.make_surface(instance_);
    select_device(options);
    create_device();
    allocator_ = std::make_unique<Allocator>(*this);
  } catch (...) {
    destroy();
    throw;
  }
}

Context::~Context() { destroy(); }

void Context::destroy() {
  allocator_.reset();
  if (device_) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (surface_) {
    vkDestroySurfaceKHR(instance_, surface_, nullptr);
    surface_ = VK_NULL_HANDLE;
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) {
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

void Context::on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* text) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++validation_errors_;
    if (print_messages_) std::fprintf(stderr, "[vulkan validation error] %s\n", text);
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    ++validation_warnings_;
    if (print_messages_) std::fprintf(stderr, "[vulkan validation warning] %s\n", text);
  }
}

void Context::create_instance(const ContextOptions& options) {
  uint32_t loader_version = 0;
  if (vkEnumerateInstanceVersion(&loader_version) != VK_SUCCESS || loader_version < VK_API_VERSION_1_3)
    throw VulkanError("the Vulkan loader does not support Vulkan 1.3.");

  Validation validation = options.validation;
  if (const char* env = std::getenv("LIKENESS_VALIDATION"); env && *env && validation != Validation::Required)
    validation = std::strcmp(env, "0") == 0 ? Validation::Off : Validation::IfAvailable;
  const bool layer_present = has_layer(kValidationLayer);
  if (validation == Validation::Required && !layer_present)
    throw VulkanError(std::string("validation is required but the layer ") + kValidationLayer +
                      " is not installed (Debian package vulkan-validationlayers).");
  const bool use_validation = validation != Validation::Off && layer_present;
  debug_utils_ = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  std::vector<const char*> layers;
  if (use_validation) layers.push_back(kValidationLayer);
  std::vector<const char*> extensions;
  for (const auto& e : options.instance_extensions) extensions.push_back(e.c_str());
  if (debug_utils_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = on_debug_message;
  messenger_info.pUserData = this;

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "likeness";
  app.pEngineName = "likeness";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = (use_validation && debug_utils_) ? &messenger_info : nullptr;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw VulkanError(std::string("no Vulkan driver found (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER).") +
                          kNoDeviceHint,
                      result);
  if (result == VK_ERROR_EXTENSION_NOT_PRESENT)
    throw VulkanError("a required Vulkan instance extension is missing (window system support?)", result);
  VK_CHECK(result);

  if (use_validation && debug_utils_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create) VK_CHECK(create(instance_, &messenger_info, nullptr, &messenger_));
  }
  if (debug_utils_)
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
}

void Context::select_device(const ContextOptions& options) {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance_, &count, devices.data());
  if (devices.empty()) throw VulkanError(std::string("no Vulkan device found.") + kNoDeviceHint);

  std::string selector = options.device_selector;
  if (const char* env = std::getenv("LIKENESS_DEVICE"); env && *env) selector = env;
  const bool by_index = !selector.empty() && std::all_of(selector.begin(), selector.end(), ::isdigit);

  int best_rank = -1;
  std::string rejected;
  for (uint32_t i = 0; i < devices.size(); ++i) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(devices[i], &props);
    if (by_index && std::stoul(selector) != i) continue;
    if (!by_index && !selector.empty() && lower(props.deviceName).find(lower(selector)) == std::string::npos)
      continue;
    if (props.apiVersion < VK_API_VERSION_1_3) {
      rejected += std::string(" ") + props.deviceName + " (Vulkan below 1.3);";
      continue;
    }
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
    vkGetPhysicalDeviceFeatures2(devices[i], &features);
    if (!f13.dynamicRendering || !f13.synchronization2) {
      rejected += std::string(" ") + props.deviceName + " (no dynamic rendering or synchronization2);";
      continue;
    }
    uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(devices[i], &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(devices[i], &family_count, families.data());
    int family = -1;
    for (uint32_t q = 0; q < family_count && family < 0; ++q) {
      const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
      if ((families[q].queueFlags & need) != need) continue;
      if (surface_) {
        VkBool32 present = VK_FALSE;
        vkGetPhysicalDeviceSurfaceSupportKHR(devices[i], q, surface_, &present);
        if (!present) continue;
      }
      family = static_cast<int>(q);
    }
    if (family < 0) {
      rejected += std::string(" ") + props.deviceName + " (no graphics+compute queue" +
                  (surface_ ? " that can present)" : ")") + ";";
      continue;
    }
    const int rank = type_rank(props.deviceType);
    if (rank > best_rank) {
      best_rank = rank;
      physical_device_ = devices[i];
      queue_family_ = static_cast<uint32_t>(family);
    }
  }
  if (!physical_device_) {
    std::string names;
    for (const auto& n : list_device_names()) names += " '" + n + "'";
    if (!selector.empty())
      throw VulkanError("no usable Vulkan device matches LIKENESS_DEVICE/selector '" + selector +
                        "'; devices:" + names + (rejected.empty() ? "" : "; rejected:" + rejected));
    throw VulkanError("no usable Vulkan 1.3 device; rejected:" + rejected);
  }

  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vkGetPhysicalDeviceProperties2(physical_device_, &props2);
  info_.name = props2.properties.deviceName;
  info_.driver_name = driver.driverName;
  info_.driver_info = driver.driverInfo;
  info_.type = props2.properties.deviceType;
  info_.api_version = props2.properties.apiVersion;
  info_.vendor_id = props2.properties.vendorID;
  info_.color_depth_sample_counts = props2.properties.limits.framebufferColorSampleCounts &
                                    props2.properties.limits.framebufferDepthSampleCounts;
  limits_ = props2.properties.limits;
}

void Context::create_device() {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  // Mandatory in 1.3; glslang's SPIR-V 1.6 output declares workgroup sizes with LocalSizeId,
  // which needs it.
  f13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};

  std::vector<const char*> extensions;
  if (surface_) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  set_name(queue_, VK_OBJECT_TYPE_QUEUE, "main_queue");
}

void Context::set_name(VkObjectType type, uint64_t handle, const std::string& name) const {
  if (!set_object_name_ || !device_ || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  set_object_name_(device_, &info);
}

void Context::wait_idle() const { VK_CHECK(vkDeviceWaitIdle(device_)); }

std::vector<std::string> list_device_names() {
  std::vector<std::string> names;
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  VkInstance instance = VK_NULL_HANDLE;
  if (vkCreateInstance(&info, nullptr, &instance) != VK_SUCCESS) return names;
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(instance, &count, devices.data());
  for (auto d : devices) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(d, &props);
    names.emplace_back(props.deviceName);
  }
  vkDestroyInstance(instance, nullptr);
  return names;
}

}  // namespace likeness::engine
