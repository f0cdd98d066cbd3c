// likeness build: the avatar package from one photograph (avatar/photo, docs/avatar.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "avatar/capture/shape_model.h"
#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/train/model_dir.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {
namespace {

// The bundled demo photo (NASA, public domain; avatar/photo/default/CREDIT).
std::filesystem::path default_photo() {
  if (const char* dir = std::getenv("LIKENESS_DATA_DIR"); dir != nullptr && dir[0] != '\0')
    return std::filesystem::path(dir) / "photo" / "astronaut.png";
  return std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar" / "photo" / "default" / "astronaut.png";
}

}  // namespace

void add_build_command(CLI::App& app) {
  struct Options {
    std::string photo, output, points, basis, shape_model = capture::kDefaultShapeModelPath;
    bool no_eyes = false, no_mouth = false;
    unsigned seed = 1;
  };
  auto options = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("build", "Build an avatar package from one photograph of a face");
  cmd->add_option("photo", options->photo, "Photograph (PNG, JPEG, ...); default: the bundled astronaut.png");
  cmd->add_option("-o,--output", options->output, "Avatar package folder to write")->required();
  cmd->add_option("--points", options->points,
                  "The 38 feature points (likeness-points JSON, e.g. an edited AVATAR/points.json) "
                  "instead of detecting them");
  cmd->add_option("--basis", options->basis, "Motion basis on the prototype; default: the committed GRID s1 model");
  cmd->add_option("--shape-model", options->shape_model, "dlib 68-point shape predictor")->capture_default_str();
  cmd->add_flag("--no-eyes", options->no_eyes, "Skip the eyeball textures");
  cmd->add_flag("--no-mouth", options->no_mouth, "Skip the mouth interior geometry");
  cmd->add_option("--seed", options->seed, "Seed of the texture synthesis")->capture_default_str();
  cmd->footer(
      "Example: likeness build photo.jpg -o face.avatar\n"
      "         (fix a point in face.avatar/points.json, then)\n"
      "         likeness build photo.jpg --points face.avatar/points.json -o face.avatar");
  cmd->callback([options] {
    const auto start = std::chrono::steady_clock::now();
    const std::filesystem::path photo_path = options->photo.empty() ? default_photo() : std::filesystem::path(options->photo);
    const photo::Photo photo = photo::load_photo(photo_path);
    photo::BuildReport report;
    report.warnings = photo.warnings;
    photo::FeaturePoints points;
    if (!options->points.empty()) {
      points = photo::load_points_json(options->points);
      if (points.image_width != uint32_t(photo.bgr.cols) || points.image_height != uint32_t(photo.bgr.rows))
        throw Error("'" + options->points + "' is for a " + std::to_string(points.image_width) + "x" +
                    std::to_string(points.image_height) + " image but '" + photo_path.string() + "' is " +
                    std::to_string(photo.bgr.cols) + "x" + std::to_string(photo.bgr.rows));
    } else {
      const auto model = capture::ShapeModel::load(options->shape_model);
      points = photo::detect_feature_points(photo, *model, photo_path.string(), report);
    }
    const mesh::Mesh prototype = mesh::load_mesh(mesh::prototype_mesh_path());
    const motion::Basis basis = motion::load_basis(
        options->basis.empty() ? train::ModelDir{train::default_model_dir()}.basis() : std::filesystem::path(options->basis));
    photo::BuildSettings settings;
    settings.eyes = !options->no_eyes;
    settings.mouth = !options->no_mouth;
    settings.seed = options->seed;
    const photo::Avatar avatar = photo::build_avatar(photo, points, prototype, basis, settings, report);
    for (const std::string& w : report.warnings) std::fprintf(stderr, "likeness: warning: %s\n", w.c_str());
    photo::save_avatar(avatar, options->output);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %s: %zu vertices (%u face), %u modes + %u blend shapes, %s points, %s%s(%.2f s)\n",
                options->output.c_str(), avatar.mesh.vertex_count(), avatar.face_vertex_count, avatar.basis.mode_count,
                avatar.basis.blend_shape_count, points.source.c_str(), avatar.eyes ? "eyes, " : "",
                avatar.mouth ? "mouth, " : "", seconds);
  });
}

}  // namespace likeness::cli
