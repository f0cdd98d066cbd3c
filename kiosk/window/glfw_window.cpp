#include "kiosk/window/glfw_window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <utility>

#include "avatar/common/error.h"
#include "engine/vk_check.h"

namespace likeness::window {
namespace {

// GLFW reports failures through a callback; the latest text goes into the error we throw.
std::string g_last_glfw_error;
void on_glfw_error(int /*code*/, const char* description) { g_last_glfw_error = description; }

std::string glfw_detail() { return g_last_glfw_error.empty() ? "" : " (GLFW: " + g_last_glfw_error + ")"; }

int g_glfw_users = 0;
constexpr int kInitAttempts = 5;

std::vector<MonitorInfo> monitors_now() {
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  std::vector<MonitorInfo> result;
  for (int i = 0; i < count; ++i) {
    MonitorInfo info;
    const char* name = glfwGetMonitorName(monitors[i]);
    info.name = name ? name : "unnamed";
    if (const GLFWvidmode* mode = glfwGetVideoMode(monitors[i])) {
      info.width = mode->width;
      info.height = mode->height;
      info.refresh_hz = mode->refreshRate;
    }
    result.push_back(info);
  }
  return result;
}

std::string describe(const std::vector<MonitorInfo>& monitors) {
  if (monitors.empty()) return "none";
  std::string text;
  for (size_t i = 0; i < monitors.size(); ++i) {
    const MonitorInfo& m = monitors[i];
    text += (i ? ", " : "") + std::to_string(i) + ": '" + m.name + "' " + std::to_string(m.width) + "x" +
            std::to_string(m.height) + "@" + std::to_string(m.refresh_hz) + "Hz";
  }
  return text;
}

}  // namespace

namespace detail {

GlfwLibrary::GlfwLibrary() {
  if (g_glfw_users == 0) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
      throw Error(
          "cannot open a window: DISPLAY is not set. Run on an X display, or start a virtual one: "
          "`Xvfb :77 -screen 0 1280x720x24 &` then `export DISPLAY=:77`.");
    glfwSetErrorCallback(on_glfw_error);
    g_last_glfw_error.clear();
    // An X server with a full listen queue refuses a connection with EAGAIN (seen with Xvfb
    // under load: about one open in ten, the next try succeeds), so a few tries before failing.
    bool started = false;
    for (int attempt = 0; attempt < kInitAttempts && !started; ++attempt) {
      if (attempt) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      started = glfwInit() == GLFW_TRUE;
    }
    if (!started)
      throw Error("cannot open a window: GLFW could not start on DISPLAY=" + std::string(display) + glfw_detail());
  }
  ++g_glfw_users;
}

GlfwLibrary::~GlfwLibrary() {
  if (--g_glfw_users == 0) glfwTerminate();
}

}  // namespace detail

std::vector<MonitorInfo> list_monitors() {
  const detail::GlfwLibrary glfw;
  return monitors_now();
}

GlfwWindow::GlfwWindow(const WindowOptions& options) {
  g_last_glfw_error.clear();  // so that a message names this failure, not an earlier one
  if (!glfwVulkanSupported())
    throw Error("cannot open a Vulkan window: GLFW found no usable Vulkan loader" + glfw_detail() +
                ". Install libvulkan1 and a driver (mesa-vulkan-drivers).");
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  if (options.monitor >= static_cast<uint32_t>(count))
    throw Error("monitor " + std::to_string(options.monitor) + " does not exist; connected monitors: " +
                describe(monitors_now()));
  GLFWmonitor* monitor = monitors[options.monitor];
  const GLFWvidmode* mode = glfwGetVideoMode(monitor);
  if (!mode) throw Error("monitor " + std::to_string(options.monitor) + " reports no video mode" + glfw_detail());

  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan draws; no GL context
  glfwWindowHint(GLFW_RESIZABLE, options.resizable ? GLFW_TRUE : GLFW_FALSE);
  if (options.fullscreen) {
    // The monitor's current mode: a mode switch on a venue display is slow and may not return.
    glfwWindowHint(GLFW_RED_BITS, mode->redBits);
    glfwWindowHint(GLFW_GREEN_BITS, mode->greenBits);
    glfwWindowHint(GLFW_BLUE_BITS, mode->blueBits);
    glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
    window_ = glfwCreateWindow(mode->width, mode->height, options.title.c_str(), monitor, nullptr);
  } else {
    // Hidden until it is placed, so it never flashes up on the wrong monitor.
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    window_ = glfwCreateWindow(static_cast<int>(options.width), static_cast<int>(options.height),
                               options.title.c_str(), nullptr, nullptr);
    if (window_) {
      int x = 0, y = 0;
      glfwGetMonitorPos(monitor, &x, &y);
      glfwSetWindowPos(window_, x + std::max(0, (mode->width - static_cast<int>(options.width)) / 2),
                       y + std::max(0, (mode->height - static_cast<int>(options.height)) / 2));
      glfwShowWindow(window_);
    }
  }
  if (!window_) throw Error("cannot open a window" + glfw_detail());
  glfwSetWindowUserPointer(window_, this);
  glfwSetFramebufferSizeCallback(window_, on_framebuffer_size);
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  framebuffer_size_ = {static_cast<uint32_t>(width), static_cast<uint32_t>(height)};
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
}

void GlfwWindow::on_framebuffer_size(GLFWwindow* window, int width, int height) {
  auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
  self->framebuffer_size_ = {static_cast<uint32_t>(std::max(width, 0)), static_cast<uint32_t>(std::max(height, 0))};
  self->resized_ = true;
}

bool GlfwWindow::take_resized() { return std::exchange(resized_, false); }

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

engine::ContextOptions GlfwWindow::context_options(engine::ContextOptions base) const {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names)
    throw Error("GLFW knows no Vulkan surface extension for this display" + glfw_detail());
  for (uint32_t i = 0; i < count; ++i) base.instance_extensions.emplace_back(names[i]);
  GLFWwindow* window = window_;
  base.make_surface = [window](VkInstance instance) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult result = glfwCreateWindowSurface(instance, window, nullptr, &surface);
    if (result != VK_SUCCESS)
      throw engine::VulkanError(std::string("cannot make a Vulkan surface for the window (glfwCreateWindowSurface: ") +
                                    engine::vk_result_name(result) + ")" + glfw_detail(),
                                result);
    return surface;
  };
  return base;
}

}  // namespace likeness::window
