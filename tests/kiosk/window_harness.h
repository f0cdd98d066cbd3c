#pragma once
// Everything a window test needs, in destruction-safe order: a window on the X display, a
// validated Context with the window's surface (tests/support's shared context has none), the
// prototype face renderer, the frame ring and the swapchain presenter.
#include <cstdint>
#include <optional>

#include "avatar/common/image_io.h"
#include "engine/context.h"
#include "engine/face_renderer.h"
#include "engine/frames.h"
#include "kiosk/app/scene.h"
#include "kiosk/window/glfw_window.h"
#include "kiosk/window/swapchain_presenter.h"

namespace likeness::test {

// The render size of the window tests; the window may be resized around it.
constexpr uint32_t kRenderWidth = 640, kRenderHeight = 480;

app::FaceScene prototype_scene();
RgbaImage prototype_texture();

class WindowHarness {
 public:
  explicit WindowHarness(const window::WindowOptions& window_options,
                         const window::PresenterOptions& presenter_options = {});

  // Runs `count` frames of the frame loop (polling window events before each). With
  // `capture_last`, the last frame that presents is also read back; its frame is returned.
  std::optional<engine::FrameContext> render_frames(uint32_t count, bool capture_last = false);

  // Declaration order is destruction order in reverse: the presenter waits for the device and
  // the ring drains before the renderer's images, the context and then the window go.
  window::GlfwWindow window;
  engine::Context context;
  app::FaceScene scene;
  RgbaImage texture;
  engine::FaceRenderer renderer;
  engine::FrameRing frames;
  window::SwapchainPresenter presenter;
  engine::FaceFrameInput input;
};

}  // namespace likeness::test
