// The avatar's whole frame (engine/avatar_renderer.h) at 1920x1080: compute pass with the
// committed GRID basis (9 modes + blink) -> eyeballs -> mouth interior -> face -> composite over
// a 1024x1024 photo. Run from a release build:
//   build-release/avatar_render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Every iteration is a real submission; with two frames in flight the time per iteration is the
// steady-state frame time (begin() waits for the frame two back). Arguments: MSAA samples, and
// fill: 0 frames the prototype face with a margin (the face covers about a third of the frame),
// 1 crops to the face so the MSAA passes cover the whole frame, as a photo avatar's mesh
// extended over the whole image will.
#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>

#include "avatar/common/image_io.h"
#include "avatar/motion/basis_file.h"
#include "engine/context.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/prototype_avatar.h"

namespace likeness {
namespace {

engine::Context& bench_context() {
  static engine::Context context;  // release build: validation off unless LIKENESS_VALIDATION=1
  return context;
}

void avatar_frames(benchmark::State& state, bool read_back) {
  auto& context = bench_context();
  const auto basis =
      motion::load_basis(std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  const bool fill = state.range(1) != 0;
  const app::AvatarAssets assets =
      app::make_prototype_avatar(basis, make_uv_checker(1024, 16), make_uv_checker(1024, 8), fill ? 0.0f : 0.15f);
  app::AvatarView view;
  view.width = 1920;
  view.height = 1080;
  view.samples = static_cast<uint32_t>(state.range(0));
  view.fit = fill ? engine::PhotoFit::Cover : engine::PhotoFit::Contain;
  view.read_back = read_back;
  app::AvatarScene scene(context, assets, view);
  // render_track's loop, driven here one frame at a time so the benchmark times each frame.
  synth::MotionTrack track;
  track.fps = 60.0;
  track.alphas = Eigen::MatrixXd::Zero(50, 9);
  track.blink.assign(50, 0.0);
  track.gaze.assign(50, {});
  for (int i = 0; i < 50; ++i) {
    track.alphas(i, 0) = 0.6 * double(i) / 50.0;  // a moving jaw, so nothing is cached between frames
    track.blink[size_t(i)] = double(i % 10) / 10.0;
    track.gaze[size_t(i)] = {double(i % 7) * 3.0 - 9.0, 0.0};
  }
  std::vector<float> alphas(9);
  int n = 0;
  for (auto _ : state) {
    const int i = n++ % 50;
    for (int k = 0; k < 9; ++k) alphas[size_t(k)] = float(track.alphas(i, k));
    app::AvatarPose pose{alphas, float(track.blink[size_t(i)]), float(track.gaze[size_t(i)].yaw), 0.0f};
    if (read_back)
      benchmark::DoNotOptimize(scene.render_frame(pose).pixels.data());
    else
      scene.submit_frame(pose);
  }
  state.counters["msaa"] = static_cast<double>(scene.renderer().samples());
}

void BM_AvatarFrame1080p(benchmark::State& state) { avatar_frames(state, false); }
void BM_AvatarFrame1080pReadback(benchmark::State& state) { avatar_frames(state, true); }
BENCHMARK(BM_AvatarFrame1080p)
    ->ArgNames({"msaa", "fill"})
    ->Args({1, 0})
    ->Args({4, 0})
    ->Args({1, 1})
    ->Args({4, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_AvatarFrame1080pReadback)->ArgNames({"msaa", "fill"})->Args({1, 0})->Args({4, 0})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace likeness

BENCHMARK_MAIN();
