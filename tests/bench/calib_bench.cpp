// Decode + solve of a full automatic capture at the resolution: projector 1280x800 (44
// Gray-code frames), camera 1280x960, the simulated rig's nominal preset. The frames are rendered
// once before timing (the CPU simulation is not part of a real capture's processing).
//   build-calib2-rel/calib_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "calib/correspondences.h"
#include "calib/decoder.h"
#include "calib/pose_solver.h"
#include "calib/sim_rig.h"
#include "calib/surface.h"

namespace {

using namespace likeness::calib;

struct Capture {
  SimSettings settings = [] {
    SimSettings s = SimSettings::preset("nominal");
    s.projector_width = 1280;
    s.projector_height = 800;
    s.camera_width = 1280;
    s.camera_height = 960;
    return s;
  }();
  Surface surface = load_surface(likeness::mesh::prototype_mesh_path());
  SimRig rig = make_sim_rig(settings, surface);
  GrayCode code{settings.projector_width, settings.projector_height};
  SimCapture capture = simulate_capture(settings, rig, surface, code);
};

const Capture& capture() {
  static const Capture c;
  return c;
}

void BM_Decode_1280x800_Camera1280x960(benchmark::State& state) {
  const Capture& c = capture();
  for (auto _ : state) benchmark::DoNotOptimize(decode_gray_code(c.capture.frames, c.code));
}

void BM_Solve_1280x800(benchmark::State& state) {
  const Capture& c = capture();
  const DecodeResult d = decode_gray_code(c.capture.frames, c.code);
  const auto corr = make_correspondences(d, c.capture.camera_view, 2);
  state.counters["correspondences"] = double(corr.size());
  for (auto _ : state) benchmark::DoNotOptimize(solve_projector(corr, c.rig.projector.intrinsics, c.rig.glass));
}

// What `calib capture` does after the last frame: decode, correspondences, solve.
void BM_DecodeAndSolve_1280x800_Camera1280x960(benchmark::State& state) {
  const Capture& c = capture();
  for (auto _ : state) {
    const DecodeResult d = decode_gray_code(c.capture.frames, c.code);
    const auto corr = make_correspondences(d, c.capture.camera_view, 2);
    benchmark::DoNotOptimize(solve_projector(corr, c.rig.projector.intrinsics, c.rig.glass));
  }
}

BENCHMARK(BM_Decode_1280x800_Camera1280x960)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_Solve_1280x800)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_DecodeAndSolve_1280x800_Camera1280x960)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
