// The avatar's whole frame (engine/avatar_renderer.h) at 1920x1080: compute pass with the
// committed GRID basis (9 modes + blink) -> eyeballs -> mouth interior -> face -> composite over
// a 1024x1024 photo. Run from a release build:
//   build-release/avatar_render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Every iteration is a real submission; with two frames in flight the time per iteration is the
// steady-state frame time (begin() waits for the frame two back). CPU time is the whole process's
// (lavapipe rasterises on its own threads), so on an idle 2-core machine a frame cannot take less
// than CPU / 2: the figure to read when other jobs make wall time noisy. Arguments: MSAA samples, and
// fill: 0 frames the prototype face with a margin (the face covers about a third of the frame),
// 1 crops to the face so the MSAA passes cover the whole frame, as a photo avatar's mesh
// extended over the whole image will; 2 is the photo avatar itself (the bundled astronaut.png
// through likeness build's library path, dlib detection in the setup).
#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>

#include "avatar/capture/shape_model.h"
#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/photo_file.h"
#include "engine/context.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/photo_avatar.h"
#include "kiosk/app/prototype_avatar.h"

namespace likeness {
namespace {

engine::Context& bench_context() {
  static engine::Context context;  // release build: validation off unless LIKENESS_VALIDATION=1
  return context;
}

// The avatar `likeness build` makes of the bundled photo (dlib points, fit, eyes, mouth), as
// `likeness say` draws it: the real pipeline, with the mesh over the whole 512 x 512 photo.
const app::AvatarAssets& photo_assets() {
  static const app::AvatarAssets assets = [] {
    const std::filesystem::path source(LIKENESS_SOURCE_DIR);
    const photo::Photo photo = photo::load_photo(source / "avatar/photo/default/astronaut.png");
    photo::BuildReport report;
    const auto model = capture::ShapeModel::load();
    const photo::FeaturePoints points = photo::detect_feature_points(photo, *model, "astronaut.png", report);
    const photo::Avatar avatar =
        photo::build_avatar(photo, points, mesh::load_mesh(mesh::prototype_mesh_path()),
                            motion::load_basis(source / "avatar/models/grid-s1/motion_basis.txt"), {}, report);
    return app::assets_from_avatar(avatar);
  }();
  return assets;
}

// fill: 0 the prototype framed with a margin, 1 the prototype cropped to the face, 2 the photo
// avatar (contained: its square photo letterboxed to 1080 x 1080 in the middle of the frame).
void avatar_frames(benchmark::State& state, bool read_back,
                   engine::PostAntiAliasing aa = engine::PostAntiAliasing::None) {
  auto& context = bench_context();
  const auto basis =
      motion::load_basis(std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  const bool photo = state.range(1) == 2;
  const bool fill = state.range(1) == 1;
  const app::AvatarAssets assets =
      photo ? photo_assets()
            : app::make_prototype_avatar(basis, make_uv_checker(1024, 16), make_uv_checker(1024, 8), fill ? 0.0f : 0.15f);
  app::AvatarView view;
  view.width = 1920;
  view.height = 1080;
  view.samples = static_cast<uint32_t>(state.range(0));
  view.fit = fill ? engine::PhotoFit::Cover : engine::PhotoFit::Contain;  // the photo avatar: as `say`
  view.read_back = read_back;
  view.aa = aa;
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
// With post-process anti-aliasing (engine/fxaa_pass.h) after the composite: `--aa fxaa`.
void BM_AvatarFrame1080pFxaa(benchmark::State& state) { avatar_frames(state, false, engine::PostAntiAliasing::Fxaa); }
// `--aa fxaa-features`: the eyes' and mouth's rectangle only.
void BM_AvatarFrame1080pFxaaFeatures(benchmark::State& state) {
  avatar_frames(state, false, engine::PostAntiAliasing::FxaaFeatures);
}
BENCHMARK(BM_AvatarFrame1080p)
    ->ArgNames({"msaa", "fill"})
    ->Args({1, 0})
    ->Args({4, 0})
    ->Args({1, 1})
    ->Args({4, 1})
    ->Args({1, 2})
    ->Args({2, 2})  // lavapipe offers 1 and 4 samples only: this runs single-sampled (counter msaa=1)
    ->Args({4, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()  // CPU: all threads (lavapipe rasterises on its own)
    ->UseRealTime();
BENCHMARK(BM_AvatarFrame1080pFxaa)
    ->ArgNames({"msaa", "fill"})
    ->Args({1, 2})  // the photo avatar as `say --samples 1 --aa fxaa`
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_AvatarFrame1080pFxaaFeatures)
    ->ArgNames({"msaa", "fill"})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_AvatarFrame1080pReadback)
    ->ArgNames({"msaa", "fill"})
    ->Args({1, 0})
    ->Args({4, 0})
    ->Args({1, 2})
    ->Args({4, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace likeness

BENCHMARK_MAIN();
