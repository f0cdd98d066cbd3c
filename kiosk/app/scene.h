#pragma once
// Glue between the avatar's files and the engine: turns a mesh (+ optional basis) and a texture
// into what FaceRenderer consumes, and renders still frames offscreen.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "engine/face_renderer.h"
#include "engine/motion_model_data.h"

namespace likeness::engine {
class Context;
}

namespace likeness::app {

struct FaceScene {
  engine::MotionModelData model;
  engine::FaceMeshData mesh;
  glm::vec3 bounds_lo{0.0f}, bounds_hi{0.0f};  // of the undeformed mesh
};

// Throws likeness::Error when the basis does not belong to the mesh (vertex count).
FaceScene make_face_scene(const mesh::Mesh& mesh, const std::optional<motion::Basis>& basis);

// The front camera used for stills, framed on the undeformed mesh so deformation shows.
glm::mat4 still_camera(const FaceScene& scene, uint32_t width, uint32_t height);

struct StillRequest {
  uint32_t width = 1024, height = 1024;
  uint32_t samples = 4;
  std::vector<float> mode_weights;
  std::vector<float> blend_weights;
  float shading = 0.0f;  // 0: unlit (photographs); 1: Lambert preview of the bare mesh
};

// Renders one frame through the full frame loop (FrameRing + OffscreenPresenter) and reads it
// back. Throws likeness::Error for weights that do not fit the model.
RgbaImage render_still(engine::Context& context, const FaceScene& scene, const RgbaImage& texture,
                       const StillRequest& request);

}  // namespace likeness::app
