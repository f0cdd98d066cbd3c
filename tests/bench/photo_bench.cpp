// likeness build's stages on a 1024 x 1024 photo (the bundled astronaut.png scaled 2x: its
// face becomes about 184 px wide). Run on one core: taskset -c 0 build-release/photo_bench
#include <filesystem>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "avatar/capture/shape_model.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/face_detection.h"

namespace {

using namespace likeness;
const std::filesystem::path kSource = LIKENESS_SOURCE_DIR;

photo::Photo photo_1024() {
  photo::Photo p = photo::load_photo(kSource / "avatar/photo/default/astronaut.png");
  cv::resize(p.bgr, p.bgr, cv::Size(1024, 1024), 0, 0, cv::INTER_CUBIC);
  return p;
}

struct Inputs {
  photo::Photo photo = photo_1024();
  std::shared_ptr<const capture::ShapeModel> model = capture::ShapeModel::load();
  mesh::Mesh prototype = mesh::load_mesh(mesh::prototype_mesh_path());
  motion::Basis basis = motion::load_basis(kSource / "avatar/models/grid-s1/motion_basis.txt");
};
const Inputs& inputs() {
  static const Inputs in;
  return in;
}

void BM_ShapeModelLoad(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(capture::ShapeModel::load());
}

void BM_DetectPoints1024(benchmark::State& state) {
  const Inputs& in = inputs();
  for (auto _ : state) {
    photo::BuildReport report;
    benchmark::DoNotOptimize(photo::detect_feature_points(in.photo, *in.model, "bench", report));
  }
}

// The HOG search on a copy of at most quick_side pixels (1024: the whole photo, as before the
// reduced search) + the 68 points on the photo.
void BM_DetectFace1024(benchmark::State& state) {
  const Inputs& in = inputs();
  const int side = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(photo::detect_face(in.photo.bgr, *in.model, "bench", {side, side}));
}

// Fit, transfer, extension, eyes (Hough + Efros-Leung) and mouth, from given points.
void BM_BuildFromPoints1024(benchmark::State& state) {
  const Inputs& in = inputs();
  photo::BuildReport report;
  const photo::FeaturePoints points = photo::detect_feature_points(in.photo, *in.model, "bench", report);
  photo::BuildSettings settings;
  settings.eyes = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(photo::build_avatar(in.photo, points, in.prototype, in.basis, settings, report));
}

// Everything `likeness build` does after loading its inputs: detection, the build, writing the package.
void BM_BuildAndSave1024(benchmark::State& state) {
  const Inputs& in = inputs();
  const auto dir = std::filesystem::temp_directory_path() / "likeness_photo_bench.avatar";
  for (auto _ : state) {
    photo::BuildReport report;
    const photo::FeaturePoints points = photo::detect_feature_points(in.photo, *in.model, "bench", report);
    photo::save_avatar(photo::build_avatar(in.photo, points, in.prototype, in.basis, {}, report), dir);
  }
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_ShapeModelLoad)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_DetectPoints1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetectFace1024)->Arg(512)->Arg(640)->Arg(1024)->ArgName("quick_side")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildFromPoints1024)->Arg(0)->Arg(1)->ArgName("eyes")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildAndSave1024)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
