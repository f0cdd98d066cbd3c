// Engine benchmarks: the motion-model compute pass at several mesh sizes, and whole face frames
// at 1080p. Run from a release build:  build-release/engine_bench --benchmark_repetitions=5
// Every iteration is a real submission on the queue; with two frames in flight the time per
// iteration is the steady-state frame time (begin() waits for the frame two back).
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "engine/context.h"
#include "engine/face_renderer.h"
#include "engine/frames.h"
#include "engine/motion_pass.h"
#include "engine/offscreen_presenter.h"
#include "engine/upload.h"
#include "kiosk/app/scene.h"
#include "tests/support/planted_model.h"

namespace likeness {
namespace {

engine::Context& bench_context() {
  static engine::Context context;  // release build: validation off unless LIKENESS_VALIDATION=1
  return context;
}

void BM_MotionPass(benchmark::State& state) {
  auto& context = bench_context();
  const auto vertices = static_cast<uint32_t>(state.range(0));
  const auto model = test::random_motion_model(vertices, 9, 1);
  engine::Uploader uploader(context);
  const engine::MotionPass pass(context, uploader, model);
  engine::FrameRing frames(context);
  const auto modes = test::random_weights(9, 1);
  const std::vector<float> blends{0.5f};
  for (auto _ : state) {
    auto& frame = frames.begin();
    pass.record(frame.cmd, modes, blends);
    frames.submit();
    frames.wait(frame);  // the dispatch alone, not overlapped with the next
  }
  state.counters["vertices"] = vertices;
  state.SetItemsProcessed(state.iterations() * vertices);
}
BENCHMARK(BM_MotionPass)->Arg(468)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond)->UseRealTime();

void face_frames(benchmark::State& state, bool read_back) {
  auto& context = bench_context();
  const uint32_t width = 1920, height = 1080;
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  // Nine planted modes plus a blend shape, as the trained model will have.
  auto scene = app::make_face_scene(face, std::nullopt);
  const auto planted = test::random_motion_model(scene.model.vertex_count, 9, 1);
  scene.model.mode_count = 9;
  scene.model.blend_shape_count = 1;
  scene.model.fields_xyz = planted.fields_xyz;
  for (auto& v : scene.model.fields_xyz) v *= 0.05f;
  const RgbaImage texture = make_uv_checker(1024, 16);
  engine::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.samples = static_cast<uint32_t>(state.range(0));
  engine::FaceRenderer renderer(context, scene.model, scene.mesh,
                                engine::TextureView{texture.width, texture.height, texture.pixels}, settings);
  engine::FrameRing frames(context);
  engine::OffscreenPresenter presenter(context, frames, read_back);
  engine::FaceFrameInput input;
  input.clip_from_model = app::still_camera(scene, width, height);
  std::vector<float> modes(9, 0.0f), blends{0.0f};
  input.mode_weights = modes;
  input.blend_weights = blends;
  uint64_t n = 0;
  for (auto _ : state) {
    modes[0] = float(n++ % 50) / 50.0f;  // a moving jaw, so nothing is cached between frames
    auto& frame = frames.begin();
    presenter.begin_frame(frame);
    renderer.record(frame.cmd, input);
    presenter.record_handoff(frame, renderer.output());
    frames.submit();
    presenter.end_frame(frame);
    if (read_back) benchmark::DoNotOptimize(presenter.read(frame).rgba.data());
  }
  frames.drain();
  state.counters["msaa"] = static_cast<double>(renderer.samples());
}

void BM_FaceFrame1080p(benchmark::State& state) { face_frames(state, false); }
void BM_FaceFrame1080pReadback(benchmark::State& state) { face_frames(state, true); }
// Argument: MSAA samples.
BENCHMARK(BM_FaceFrame1080p)->ArgName("msaa")->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FaceFrame1080pReadback)->ArgName("msaa")->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace likeness

BENCHMARK_MAIN();
