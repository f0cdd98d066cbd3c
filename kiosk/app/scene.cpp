#include "kiosk/app/scene.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "avatar/common/error.h"
#include "engine/camera.h"
#include "engine/context.h"
#include "engine/frames.h"
#include "engine/offscreen_presenter.h"

namespace likeness::app {

FaceScene make_face_scene(const mesh::Mesh& mesh, const std::optional<motion::Basis>& basis) {
  FaceScene scene;
  const auto vertex_count = static_cast<uint32_t>(mesh.vertex_count());
  scene.model.vertex_count = vertex_count;
  scene.model.base_xyz.reserve(size_t(vertex_count) * 3);
  scene.bounds_lo = scene.bounds_hi = mesh.positions.empty() ? glm::vec3(0.0f) : mesh.positions[0];
  for (const auto& p : mesh.positions) {
    scene.model.base_xyz.insert(scene.model.base_xyz.end(), {p.x, p.y, p.z});
    scene.bounds_lo = glm::min(scene.bounds_lo, p);
    scene.bounds_hi = glm::max(scene.bounds_hi, p);
  }
  if (basis) {
    if (basis->vertex_count != vertex_count)
      throw Error("the basis has " + std::to_string(basis->vertex_count) + " vertices but the mesh has " +
                  std::to_string(vertex_count) + ": they do not belong together");
    scene.model.mode_count = basis->mode_count;
    scene.model.blend_shape_count = basis->blend_shape_count;
    scene.model.fields_xyz = basis->fields_xyz;
  }
  for (const auto& uv : mesh.uvs) scene.mesh.uvs.insert(scene.mesh.uvs.end(), {uv.x, uv.y});
  for (const auto& t : mesh.triangles) scene.mesh.indices.insert(scene.mesh.indices.end(), {t[0], t[1], t[2]});
  return scene;
}

glm::mat4 still_camera(const FaceScene& scene, uint32_t width, uint32_t height) {
  return engine::fit_front_orthographic(scene.bounds_lo, scene.bounds_hi, float(width) / float(height));
}

RgbaImage render_still(engine::Context& context, const FaceScene& scene, const RgbaImage& texture,
                       const StillRequest& request) {
  if (request.mode_weights.size() > scene.model.mode_count)
    throw Error(std::to_string(request.mode_weights.size()) + " alphas given but the basis has " +
                std::to_string(scene.model.mode_count) + " modes");
  if (request.blend_weights.size() > scene.model.blend_shape_count)
    throw Error(std::to_string(request.blend_weights.size()) + " blend weights given but the basis has " +
                std::to_string(scene.model.blend_shape_count) + " blend shapes");
  engine::RenderSettings settings;
  settings.width = request.width;
  settings.height = request.height;
  settings.samples = request.samples;
  std::optional<engine::FaceRenderer> renderer;
  try {
    renderer.emplace(context, scene.model, scene.mesh,
                     engine::TextureView{texture.width, texture.height, texture.pixels}, settings);
  } catch (const std::invalid_argument& e) {
    throw Error(e.what());
  }
  engine::FrameRing frames(context);
  engine::OffscreenPresenter presenter(context, frames);
  engine::FrameContext& frame = frames.begin();
  presenter.begin_frame(frame);
  engine::FaceFrameInput input;
  input.mode_weights = request.mode_weights;
  input.blend_weights = request.blend_weights;
  input.clip_from_model = still_camera(scene, request.width, request.height);
  input.light.w = request.shading;
  renderer->record(frame.cmd, input);
  presenter.record_handoff(frame, renderer->output());
  frames.submit();
  presenter.end_frame(frame);
  engine::Pixels pixels = presenter.read(frame);
  RgbaImage image;
  image.width = pixels.width;
  image.height = pixels.height;
  image.pixels = std::move(pixels.rgba);
  return image;
}

}  // namespace likeness::app
