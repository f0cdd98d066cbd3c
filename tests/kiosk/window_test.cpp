// The window path end to end on an X display (CI: Xvfb): the prototype face rendered through
// the swapchain presenter must look, on screen, like the offscreen render of the same scene;
// resizing rebuilds the swapchain without validation errors. Frame rates are printed, never
// asserted.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "kiosk/app/scene.h"
#include "kiosk/window/letterbox.h"
#include "kiosk/window/x11_screenshot.h"
#include "tests/kiosk/window_harness.h"
#include "tests/support/golden.h"
#include "tests/support/planted_basis.h"
#include "tests/support/expect_error.h"

namespace likeness {
namespace {

// A screenshot passes through the X server's 24-bit visual; allow a little, never a lot.
constexpr test::Tolerance kScreenTolerance{8, 0.005};
// The swapchain holds a 1:1 blit of the renderer's output: it must match exactly.
constexpr test::Tolerance kExact{0, 0.0};

bool has_display() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

constexpr const char* kNoDisplay =
    "DISPLAY is not set: the window tests need an X display. `./run test` starts Xvfb; by hand: "
    "`Xvfb :77 -screen 0 1280x720x24 &` and `export DISPLAY=:77`.";

window::WindowOptions window_options(uint32_t width, uint32_t height) {
  window::WindowOptions options;
  options.width = width;
  options.height = height;
  options.title = "likeness window test";
  return options;
}

RgbaImage to_image(engine::Pixels pixels) {
  RgbaImage image;
  image.width = pixels.width;
  image.height = pixels.height;
  image.pixels = std::move(pixels.rgba);
  return image;
}

// The window shows no alpha: compare colour only.
RgbaImage opaque(RgbaImage image) {
  for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

RgbaImage offscreen_render(engine::Context& context, const app::FaceScene& scene, const RgbaImage& texture,
                           std::vector<float> alphas = {}) {
  app::StillRequest request;
  request.width = test::kRenderWidth;
  request.height = test::kRenderHeight;
  request.mode_weights = std::move(alphas);
  return opaque(app::render_still(context, scene, texture, request));
}

RgbaImage solid(uint32_t width, uint32_t height, const uint8_t rgba[4]) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(size_t(width) * height * 4);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = rgba[i % 4];
  return image;
}

const uint8_t* pixel(const RgbaImage& image, uint32_t x, uint32_t y) {
  return &image.pixels[(size_t(y) * image.width + x) * 4];
}

// Mesa's X11 WSI may hand an image to the X server from its own thread after
// vkQueuePresentKHR returns. The scene is static, so presenting a few more frames until the
// screen matches (bounded by a count, never by time) only waits out that lag; a real mismatch
// fails every attempt.
test::GoldenResult screen_matches(test::WindowHarness& h, const RgbaImage& expected, RgbaImage& screen) {
  test::GoldenResult result;
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (attempt) {
      h.render_frames(3);
      h.frames.drain();
    }
    screen = window::screenshot_x11(h.window);
    result = test::compare_images(expected, screen, kScreenTolerance);
    if (result.passed) {
      if (attempt) std::printf("[window] the screen caught up after %d more presents\n", 3 * attempt);
      break;
    }
  }
  return result;
}

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(has_display()) << kNoDisplay; }
};

TEST(WindowSetup, MissingDisplayIsNamedInTheError) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  EXPECT_ERROR_CONTAINS(window::GlfwWindow window(window_options(64, 64)), "DISPLAY is not set")
      << "a window opened without DISPLAY";
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
}

TEST_F(WindowTest, MonitorOutOfRangeListsTheMonitors) {
  window::WindowOptions options = window_options(64, 64);
  options.fullscreen = true;
  options.monitor = 7;
  EXPECT_ERROR_CONTAINS(window::GlfwWindow window(options), "monitor 7 does not exist", "0: '")
      << "monitor 7 was accepted; the message should list monitor 0";
  EXPECT_FALSE(window::list_monitors().empty());
}

TEST_F(WindowTest, PresentedFaceMatchesTheOffscreenRender) {
  test::WindowHarness h(window_options(test::kRenderWidth, test::kRenderHeight));
  ASSERT_EQ(h.presenter.extent().width, test::kRenderWidth);
  ASSERT_EQ(h.presenter.extent().height, test::kRenderHeight);

  const auto start = std::chrono::steady_clock::now();
  const auto last = h.render_frames(120, /*capture_last=*/true);
  h.frames.drain();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[window] 120 frames at %ux%u, %s, on %s: %.1f frames/s\n", test::kRenderWidth, test::kRenderHeight,
              window::present_mode_name(h.presenter.present_mode()), h.context.info().name.c_str(), 120.0 / seconds);
  ASSERT_TRUE(last) << "the last frame was skipped";
  EXPECT_EQ(h.presenter.frames_presented(), 120u);
  EXPECT_EQ(h.presenter.swapchains_built(), 1u) << "nothing resized the window, yet the swapchain was rebuilt";

  const RgbaImage presented = opaque(to_image(h.presenter.read_capture(*last)));
  const RgbaImage expected = offscreen_render(h.context, h.scene, h.texture);
  const auto swapchain_vs_offscreen = test::compare_images(expected, presented, kExact);
  EXPECT_TRUE(swapchain_vs_offscreen.passed) << "swapchain image: " << swapchain_vs_offscreen.message;
  RgbaImage screen;
  const auto screen_vs_offscreen = screen_matches(h, expected, screen);
  EXPECT_TRUE(screen_vs_offscreen.passed) << "X screenshot: " << screen_vs_offscreen.message;

  // Negative controls: the screenshot must not pass for a different face or an empty frame.
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  const app::FaceScene deformed_scene = app::make_face_scene(face, test::planted_jaw_and_widen_basis(face));
  const RgbaImage deformed = offscreen_render(h.context, deformed_scene, h.texture, {1.0f, 1.0f});
  const auto vs_deformed = test::compare_images(deformed, screen, kScreenTolerance);
  EXPECT_FALSE(vs_deformed.passed) << "the screenshot also matches a deformed face";
  EXPECT_GT(vs_deformed.fraction_over, 0.01);
  const uint8_t background[4] = {expected.pixels[0], expected.pixels[1], expected.pixels[2], 255};
  const auto vs_blank = test::compare_images(solid(screen.width, screen.height, background), screen, kScreenTolerance);
  EXPECT_FALSE(vs_blank.passed) << "the screenshot is only background";
  EXPECT_GT(vs_blank.fraction_over, 0.05);

  EXPECT_EQ(h.context.validation_errors(), 0u) << "Vulkan validation errors (printed above)";
}

TEST_F(WindowTest, ResizeRebuildsTheSwapchainAndLetterboxes) {
  test::WindowHarness h(window_options(test::kRenderWidth, test::kRenderHeight));
  h.render_frames(30);
  glfwSetWindowSize(h.window.handle(), 800, 400);
  // The new size arrives with a later event; give it a bounded number of frames, not a time.
  for (int i = 0; i < 60 && h.presenter.extent().width != 800; ++i) h.render_frames(1);
  ASSERT_EQ(h.presenter.extent().width, 800u);
  ASSERT_EQ(h.presenter.extent().height, 400u);
  EXPECT_GE(h.presenter.swapchains_built(), 2u);
  const auto last = h.render_frames(30, /*capture_last=*/true);
  ASSERT_TRUE(last);
  h.frames.drain();

  // 640x480 fitted into 800x400: 533x400 in the middle, black bars left and right.
  const RgbaImage presented = opaque(to_image(h.presenter.read_capture(*last)));
  ASSERT_EQ(presented.width, 800u);
  ASSERT_EQ(presented.height, 400u);
  const window::FitRect rect = window::fit_inside({test::kRenderWidth, test::kRenderHeight}, {800, 400});
  EXPECT_EQ(rect.x1 - rect.x0, 533);
  for (const uint32_t x : {0u, uint32_t(rect.x0 - 1), uint32_t(rect.x1), 799u}) {
    const uint8_t* p = pixel(presented, x, 200);
    EXPECT_EQ(int(p[0]) + int(p[1]) + int(p[2]), 0) << "bar pixel at x=" << x << " is not the letterbox colour";
  }
  const uint8_t* inside = pixel(presented, uint32_t(rect.x0 + 1), 200);
  EXPECT_GT(int(inside[0]) + int(inside[1]) + int(inside[2]), 0) << "the fitted frame starts later than planned";
  // What the swapchain held is what the display shows.
  RgbaImage screen;
  const auto letterboxed = screen_matches(h, presented, screen);
  EXPECT_TRUE(letterboxed.passed) << "X screenshot after resize: " << letterboxed.message;

  // And back: the original size shows the unscaled render again.
  glfwSetWindowSize(h.window.handle(), test::kRenderWidth, test::kRenderHeight);
  for (int i = 0; i < 60 && h.presenter.extent().width != test::kRenderWidth; ++i) h.render_frames(1);
  ASSERT_EQ(h.presenter.extent().width, test::kRenderWidth);
  const auto back = h.render_frames(10, /*capture_last=*/true);
  ASSERT_TRUE(back);
  h.frames.drain();
  const RgbaImage expected = offscreen_render(h.context, h.scene, h.texture);
  const auto restored = test::compare_images(expected, opaque(to_image(h.presenter.read_capture(*back))), kExact);
  EXPECT_TRUE(restored.passed) << "swapchain after resizing back: " << restored.message;
  const auto restored_screen = screen_matches(h, expected, screen);
  EXPECT_TRUE(restored_screen.passed) << "X screenshot after resizing back: " << restored_screen.message;

  EXPECT_EQ(h.context.validation_errors(), 0u) << "Vulkan validation errors (printed above)";
}

TEST_F(WindowTest, FullscreenUsesTheMonitorsCurrentMode) {
  const auto monitors = window::list_monitors();
  ASSERT_FALSE(monitors.empty());
  window::WindowOptions options = window_options(320, 240);  // ignored in fullscreen
  options.fullscreen = true;
  test::WindowHarness h(options);
  h.render_frames(10);
  h.frames.drain();
  EXPECT_EQ(h.window.framebuffer_size().width, uint32_t(monitors[0].width));
  EXPECT_EQ(h.window.framebuffer_size().height, uint32_t(monitors[0].height));
  EXPECT_EQ(h.presenter.extent().width, uint32_t(monitors[0].width));
  EXPECT_EQ(h.presenter.extent().height, uint32_t(monitors[0].height));
  EXPECT_EQ(h.presenter.frames_presented(), 10u);
  EXPECT_EQ(h.context.validation_errors(), 0u) << "Vulkan validation errors (printed above)";
}

TEST_F(WindowTest, OtherPresentModesFallBackOrWork) {
  for (const auto mode : {window::PresentMode::Mailbox, window::PresentMode::Immediate}) {
    window::PresenterOptions options;
    options.present_mode = mode;
    test::WindowHarness h(window_options(test::kRenderWidth, test::kRenderHeight), options);
    const auto start = std::chrono::steady_clock::now();
    h.render_frames(60);
    h.frames.drain();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const VkPresentModeKHR got = h.presenter.present_mode();
    const VkPresentModeKHR asked =
        mode == window::PresentMode::Mailbox ? VK_PRESENT_MODE_MAILBOX_KHR : VK_PRESENT_MODE_IMMEDIATE_KHR;
    EXPECT_TRUE(got == asked || got == VK_PRESENT_MODE_FIFO_KHR) << window::present_mode_name(got);
    std::printf("[window] asked %s, got %s: %.1f frames/s\n", window::present_mode_name(asked),
                window::present_mode_name(got), 60.0 / seconds);
    EXPECT_EQ(h.presenter.frames_presented(), 60u);
    EXPECT_EQ(h.context.validation_errors(), 0u) << "Vulkan validation errors (printed above)";
  }
}

}  // namespace
}  // namespace likeness
