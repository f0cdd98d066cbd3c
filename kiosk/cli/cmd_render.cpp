// likeness render: one frame of a mesh (optionally deformed by basis fields) to a PNG.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "engine/context.h"
#include "kiosk/app/scene.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {

void add_render_command(CLI::App& app) {
  struct Options {
    std::string mesh, texture = "checker", basis, output;
    std::vector<float> alphas, blends;
    uint32_t width = 1024, height = 1024, samples = 4;
    float shading = 0.0f;
  };
  auto options = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("render", "Render one frame of a face mesh offscreen to a PNG");
  cmd->add_option("--mesh", options->mesh, "Mesh file (likeness-mesh); default: the prototype face")
      ->check(CLI::ExistingFile);
  cmd->add_option("--texture", options->texture, "Texture image, or 'checker' for a UV test texture")
      ->capture_default_str();
  cmd->add_option("--basis", options->basis, "Basis fields (likeness-basis) for the mesh")->check(CLI::ExistingFile);
  cmd->add_option("--alphas", options->alphas, "Mode weights alpha_1,alpha_2,... (needs --basis)")->delimiter(',');
  cmd->add_option("--blends", options->blends, "Blend-shape weights b_1,... (needs --basis)")->delimiter(',');
  cmd->add_option("--width", options->width, "Output width in pixels")->capture_default_str()->check(CLI::Range(1, 16384));
  cmd->add_option("--height", options->height, "Output height in pixels")->capture_default_str()->check(CLI::Range(1, 16384));
  cmd->add_option("--samples", options->samples, "MSAA samples (1, 2, 4, 8)")->capture_default_str()->check(CLI::IsMember({1, 2, 4, 8}));
  cmd->add_option("--shading", options->shading, "Mix in Lambert shading, 0 (unlit, for photos) to 1")
      ->capture_default_str()->check(CLI::Range(0.0f, 1.0f));
  cmd->add_option("-o,--output", options->output, "Output PNG")->required();
  cmd->footer("Example: likeness render --texture checker --basis planted.basis --alphas 0.5,-0.2 -o face.png");
  cmd->callback([options] {
    const mesh::Mesh face =
        mesh::load_mesh(options->mesh.empty() ? mesh::prototype_mesh_path() : std::filesystem::path(options->mesh));
    std::optional<motion::Basis> basis;
    if (!options->basis.empty()) basis = motion::load_basis(options->basis);
    const RgbaImage texture = options->texture == "checker" ? make_uv_checker(1024, 16)
                                                            : load_image_rgba(options->texture);
    const app::FaceScene scene = app::make_face_scene(face, basis);
    engine::Context context;
    app::StillRequest request;
    request.width = options->width;
    request.height = options->height;
    request.samples = options->samples;
    request.mode_weights = options->alphas;
    request.blend_weights = options->blends;
    request.shading = options->shading;
    const RgbaImage image = app::render_still(context, scene, texture, request);
    save_png(image, options->output);
    std::printf("wrote %s (%ux%u, %s)\n", options->output.c_str(), image.width, image.height,
                context.info().name.c_str());
  });
}

}  // namespace likeness::cli
