#pragma once
// The kiosk's window: GLFW initialised and a window made without a client API, because the
// engine draws with Vulkan. Also hands the engine the two window-system pieces it needs
// (instance extensions and a surface factory), so that engine/ never includes GLFW.
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/context.h"

struct GLFWwindow;

namespace likeness::window {

struct WindowOptions {
  uint32_t width = 1280, height = 720;  // ignored when fullscreen: the monitor's mode is used
  std::string title = "Likeness";
  bool fullscreen = false;
  uint32_t monitor = 0;  // into glfwGetMonitors() (0: primary): fullscreen there, or a window centred on it
  bool resizable = true;
};

// What `likeness` can say about the displays (for error messages and `likeness info`).
struct MonitorInfo {
  std::string name;
  int width = 0, height = 0, refresh_hz = 0;  // current video mode
};

namespace detail {
// glfwInit/glfwTerminate are process-wide while windows are per object: each user holds one of
// these, so that closing one window does not terminate GLFW under another.
class GlfwLibrary {
 public:
  GlfwLibrary();  // throws likeness::Error naming DISPLAY when there is no display
  ~GlfwLibrary();
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};
}  // namespace detail

class GlfwWindow {
 public:
  // Throws likeness::Error when there is no display (names DISPLAY), GLFW cannot start, GLFW
  // finds no Vulkan support, or options.monitor is not one of the connected monitors (the
  // message lists them).
  explicit GlfwWindow(const WindowOptions& options);
  ~GlfwWindow();
  // The framebuffer-size callback points at this object, so it stays where it was made.
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }

  // `base` with the window's instance extensions added and a make_surface that creates this
  // window's surface. The Context owns the surface: destroy the Context before this window.
  engine::ContextOptions context_options(engine::ContextOptions base = {}) const;

  // Framebuffer size in pixels as last reported by GLFW (0x0 while minimised).
  VkExtent2D framebuffer_size() const { return framebuffer_size_; }
  // True once after each framebuffer resize; the presenter rebuilds its swapchain then.
  bool take_resized();

  bool should_close() const;

 private:
  static void on_framebuffer_size(GLFWwindow* window, int width, int height);

  detail::GlfwLibrary library_;  // first: initialised before, and terminated after, the window
  GLFWwindow* window_ = nullptr;
  VkExtent2D framebuffer_size_{0, 0};
  bool resized_ = false;
};

// Connected monitors in glfwGetMonitors() order. Throws like GlfwWindow when GLFW cannot start.
std::vector<MonitorInfo> list_monitors();

}  // namespace likeness::window
