#include "tests/kiosk/window_harness.h"

#include <GLFW/glfw3.h>

#include "avatar/mesh/mesh.h"

namespace likeness::test {
namespace {

engine::ContextOptions validated() {
  engine::ContextOptions options;
  options.validation = engine::Validation::Required;  // any validation error fails the test
  return options;
}

engine::RenderSettings render_settings() {
  engine::RenderSettings settings;
  settings.width = kRenderWidth;
  settings.height = kRenderHeight;
  return settings;  // samples and clear colour as app::render_still uses them
}

}  // namespace

app::FaceScene prototype_scene() {
  return app::make_face_scene(mesh::load_mesh(mesh::prototype_mesh_path()), std::nullopt);
}

RgbaImage prototype_texture() { return make_uv_checker(512, 16); }

WindowHarness::WindowHarness(const window::WindowOptions& window_options,
                             const window::PresenterOptions& presenter_options)
    : window(window_options),
      context(window.context_options(validated())),
      scene(prototype_scene()),
      texture(prototype_texture()),
      renderer(context, scene.model, scene.mesh, engine::TextureView{texture.width, texture.height, texture.pixels},
               render_settings()),
      frames(context),
      presenter(context, frames, window, presenter_options) {
  input.clip_from_model = app::still_camera(scene, kRenderWidth, kRenderHeight);
}

std::optional<engine::FrameContext> WindowHarness::render_frames(uint32_t count, bool capture_last) {
  std::optional<engine::FrameContext> captured;
  for (uint32_t i = 0; i < count; ++i) {
    glfwPollEvents();
    engine::FrameContext& frame = frames.begin();
    if (presenter.begin_frame(frame)) {
      if (capture_last && i + 1 == count) presenter.capture_next_frame();
      renderer.record(frame.cmd, input);
      presenter.record_handoff(frame, renderer.output());
      if (capture_last && i + 1 == count) captured = frame;
    }
    frames.submit(presenter.submit_waits(frame), presenter.submit_signals(frame));
    presenter.end_frame(frame);
  }
  return captured;
}

}  // namespace likeness::test
