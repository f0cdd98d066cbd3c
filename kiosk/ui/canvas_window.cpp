#include "kiosk/ui/canvas_window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "avatar/common/error.h"

namespace likeness::ui {
namespace {

// GLFW's user pointer belongs to GlfwWindow (its resize callback), so the canvas finds itself
// through this list; a process has a window or two, never many.
std::vector<std::pair<GLFWwindow*, CanvasWindow*>> g_canvases;

Key to_key(int key) {
  switch (key) {
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER: return Key::Enter;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_BACKSPACE: return Key::Backspace;
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_S: return Key::S;
    case GLFW_KEY_Z: return Key::Z;
    case GLFW_KEY_N: return Key::N;
    case GLFW_KEY_R: return Key::R;
    default: return Key::Other;
  }
}

int button_index(int button) {
  switch (button) {
    case GLFW_MOUSE_BUTTON_LEFT: return 0;
    case GLFW_MOUSE_BUTTON_RIGHT: return 1;
    case GLFW_MOUSE_BUTTON_MIDDLE: return 2;
    default: return button;
  }
}

}  // namespace

CanvasWindow::CanvasWindow(const window::WindowOptions& options)
    : window_(options), context_(window_.context_options()), frames_(context_), presenter_(context_, frames_, window_) {
  g_canvases.emplace_back(window_.handle(), this);
  GLFWwindow* w = window_.handle();
  glfwSetMouseButtonCallback(w, on_mouse_button);
  glfwSetCursorPosCallback(w, on_cursor);
  glfwSetKeyCallback(w, on_key);
  glfwSetWindowRefreshCallback(w, on_refresh);
  glfwSetWindowCloseCallback(w, on_close);
  last_size_ = size();
  // Where the pointer is before any motion (a press with no motion before it uses this; GLFW
  // also reports the position when the pointer enters the window).
  double wx = 0, wy = 0;
  glfwGetCursorPos(w, &wx, &wy);
  to_canvas(wx, wy, cursor_x_, cursor_y_);
  push({UiEvent::Type::Resized});  // the first picture
}

CanvasWindow::~CanvasWindow() {
  GLFWwindow* w = window_.handle();
  glfwSetMouseButtonCallback(w, nullptr);
  glfwSetCursorPosCallback(w, nullptr);
  glfwSetKeyCallback(w, nullptr);
  glfwSetWindowRefreshCallback(w, nullptr);
  glfwSetWindowCloseCallback(w, nullptr);
  std::erase_if(g_canvases, [this](const auto& entry) { return entry.second == this; });
}

CanvasWindow* CanvasWindow::from(GLFWwindow* window) {
  for (const auto& [w, canvas] : g_canvases)
    if (w == window) return canvas;
  return nullptr;
}

void CanvasWindow::to_canvas(double wx, double wy, double& x, double& y) const {
  // Cursor positions are in screen coordinates; the canvas is in framebuffer pixels (equal on
  // X11 without scaling, different on high-density displays).
  int ww = 0, wh = 0;
  glfwGetWindowSize(window_.handle(), &ww, &wh);
  const VkExtent2D fb = size();
  x = ww > 0 ? wx * double(fb.width) / ww : wx;
  y = wh > 0 ? wy * double(fb.height) / wh : wy;
}

void CanvasWindow::push(UiEvent event) {
  // Keys carry the pointer's position too, for a tool that acts on what is under it.
  if (event.type == UiEvent::Type::KeyDown) {
    event.x = cursor_x_;
    event.y = cursor_y_;
  }
  queue_.push_back(event);
}

void CanvasWindow::on_mouse_button(GLFWwindow* window, int button, int action, int mods) {
  CanvasWindow* self = from(window);
  if (!self || (action != GLFW_PRESS && action != GLFW_RELEASE)) return;
  // The position of the last motion event, not glfwGetCursorPos: that asks the X server where
  // the pointer is now, which is later than this press when events arrive in a batch.
  self->push(mouse_event(action == GLFW_PRESS ? UiEvent::Type::MouseDown : UiEvent::Type::MouseUp, self->cursor_x_,
                         self->cursor_y_, mods, button_index(button)));
}

void CanvasWindow::on_cursor(GLFWwindow* window, double x, double y) {
  CanvasWindow* self = from(window);
  if (!self) return;
  self->to_canvas(x, y, self->cursor_x_, self->cursor_y_);
  // Shift is read now, not from the last key event: a slow drag starts or stops the moment
  // Shift is pressed or let go, mid-drag.
  int mods = 0;
  if (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
    mods |= kShift;
  if (glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
      glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS)
    mods |= kControl;
  self->push(mouse_event(UiEvent::Type::MouseMove, self->cursor_x_, self->cursor_y_, mods));
}

void CanvasWindow::on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  CanvasWindow* self = from(window);
  if (!self || action == GLFW_RELEASE) return;
  self->push(key_event(to_key(key), mods, action == GLFW_REPEAT));
}

void CanvasWindow::on_refresh(GLFWwindow* window) {
  if (CanvasWindow* self = from(window)) self->push({UiEvent::Type::Resized});
}

void CanvasWindow::on_close(GLFWwindow* window) {
  if (CanvasWindow* self = from(window)) self->push({UiEvent::Type::Close});
}

std::vector<UiEvent> CanvasWindow::wait_events(double timeout_s) {
  if (queue_.empty()) {
    if (timeout_s > 0)
      glfwWaitEventsTimeout(timeout_s);
    else
      glfwPollEvents();
  } else {
    glfwPollEvents();
  }
  const VkExtent2D now = size();
  if (now.width != last_size_.width || now.height != last_size_.height) {
    last_size_ = now;
    queue_.push_back({UiEvent::Type::Resized});
  }
  std::vector<UiEvent> events(queue_.begin(), queue_.end());
  queue_.clear();
  return events;
}

bool CanvasWindow::present(const cv::Mat& rgba) {
  if (rgba.type() != CV_8UC4 || rgba.empty())
    throw std::logic_error("CanvasWindow::present takes a non-empty CV_8UC4 image");
  const auto width = uint32_t(rgba.cols), height = uint32_t(rgba.rows);
  engine::FrameContext& frame = frames_.begin();
  bool shown = false;
  if (presenter_.begin_frame(frame)) {
    if (canvas_.get() == VK_NULL_HANDLE || canvas_.extent().width != width || canvas_.extent().height != height) {
      // The frame before may still blit from the old image: it goes when this slot comes round.
      if (canvas_.get() != VK_NULL_HANDLE) frames_.retire(std::move(canvas_));
      engine::ImageDesc desc;
      desc.width = width;
      desc.height = height;
      desc.format = VK_FORMAT_R8G8B8A8_UNORM;
      // COLOR_ATTACHMENT: the presenter takes the picture in that layout, as from a renderer.
      desc.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
      canvas_ = engine::Image(context_, desc, "ui_canvas");
    }
    // This slot's previous frame has finished (begin() waited for its fence), so its staging
    // buffer is free to overwrite.
    engine::Buffer& staging = staging_[frame.slot];
    const VkDeviceSize bytes = VkDeviceSize(width) * height * 4;
    if (staging.size() != bytes)
      staging = engine::Buffer(context_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, engine::MemoryUse::Upload,
                               "ui_canvas_staging" + std::to_string(frame.slot));
    auto* dst = static_cast<uint8_t*>(staging.mapped());
    const size_t row = size_t(width) * 4;
    for (int y = 0; y < rgba.rows; ++y) std::memcpy(dst + size_t(y) * row, rgba.ptr<uint8_t>(y), row);
    staging.flush_after_write();

    const VkCommandBuffer cmd = frame.cmd;
    // UNDEFINED: the whole image is overwritten. The last frame's blit read it: wait for that.
    engine::transition_image(cmd, canvas_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE,
                             VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyBufferToImage(cmd, staging, canvas_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    // The presenter's hand-off expects a renderer's output (colour-attachment layout) and
    // blits from it; the copy's write is made visible to that blit here.
    engine::transition_image(cmd, canvas_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT,
                             VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                             VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    presenter_.record_handoff(frame, canvas_);
    shown = true;
  }
  frames_.submit(presenter_.submit_waits(frame), presenter_.submit_signals(frame));
  presenter_.end_frame(frame);
  last_frame_ = frame;
  return shown;
}

bool CanvasWindow::present_and_wait(const cv::Mat& rgba) {
  // A frame skipped for a swapchain rebuild shows nothing: try again (a rebuild happens once).
  for (int attempt = 0; attempt < 3; ++attempt) {
    glfwPollEvents();
    if (present(rgba)) {
      frames_.wait(last_frame_);
      return true;
    }
  }
  return false;
}

}  // namespace likeness::ui
