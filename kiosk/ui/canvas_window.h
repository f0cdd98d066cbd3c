#pragma once
// A window that shows a CPU-drawn picture: the interactive tools (points editor, calibration
// windows) draw their whole view with OpenCV into an RGBA image and hand it here; this uploads
// it into an engine image and presents it through the swapchain presenter. Mouse and key input
// comes back as a queue of ui::UiEvent in canvas pixels.
//
// Why CPU drawing: the views are a photo or a projector frame with lines, crosses and text on
// top, redrawn only when something changes; OpenCV draws all of that, and the Vulkan side stays
// one buffer-to-image copy per shown frame. The frame loop habits are the engine's: the ring's
// own fence per slot, never a device wait per frame.
#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "engine/context.h"
#include "engine/frames.h"
#include "engine/resources.h"
#include "kiosk/ui/ui_event.h"
#include "kiosk/window/glfw_window.h"
#include "kiosk/window/swapchain_presenter.h"

struct GLFWwindow;

namespace likeness::ui {

class CanvasWindow {
 public:
  // Throws likeness::Error when there is no display, no monitor `options.monitor`, or no
  // Vulkan device that can present to the window.
  explicit CanvasWindow(const window::WindowOptions& options);
  ~CanvasWindow();
  CanvasWindow(const CanvasWindow&) = delete;
  CanvasWindow& operator=(const CanvasWindow&) = delete;

  // The drawable size in pixels: a picture of this size is shown 1:1 (others are letterboxed).
  VkExtent2D size() const { return window_.framebuffer_size(); }

  // Waits up to `timeout_s` for input (0: only what has arrived), then returns every event
  // since the last call, oldest first. A Resized event means: draw again at size(); the
  // window also asks for that when the X server lost its contents (expose).
  std::vector<UiEvent> wait_events(double timeout_s);

  // Shows `rgba` (CV_8UC4, R G B A). Returns false when the frame could not be shown (window
  // minimised, swapchain just rebuilt): the caller presents again on its next turn.
  bool present(const cv::Mat& rgba);
  // present(), then blocks until the GPU has copied that frame into the swapchain image and the
  // present is queued: what a capture needs before it waits out the display's latency. Not for
  // interactive loops (those never wait for a frame).
  bool present_and_wait(const cv::Mat& rgba);

  bool should_close() const { return window_.should_close(); }
  uint64_t frames_presented() const { return presenter_.frames_presented(); }
  const std::string& device_name() const { return context_.info().name; }
  GLFWwindow* handle() const { return window_.handle(); }

 private:
  static CanvasWindow* from(GLFWwindow* window);
  static void on_mouse_button(GLFWwindow* window, int button, int action, int mods);
  static void on_cursor(GLFWwindow* window, double x, double y);
  static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void on_refresh(GLFWwindow* window);
  static void on_close(GLFWwindow* window);
  void to_canvas(double wx, double wy, double& x, double& y) const;
  void push(UiEvent event);

  // Declaration order is destruction order reversed: the presenter waits for the device
  // before the canvas image and staging buffers that frames in flight may still read go.
  window::GlfwWindow window_;
  engine::Context context_;
  engine::FrameRing frames_;
  engine::Image canvas_;
  std::array<engine::Buffer, engine::FrameRing::kFramesInFlight> staging_;
  window::SwapchainPresenter presenter_;

  std::deque<UiEvent> queue_;
  double cursor_x_ = 0, cursor_y_ = 0;  // canvas pixels
  VkExtent2D last_size_{0, 0};
  engine::FrameContext last_frame_;
};

}  // namespace likeness::ui
