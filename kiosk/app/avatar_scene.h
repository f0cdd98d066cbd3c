#pragma once
// Glue between an avatar's parts (plain structs: mesh, basis, textures, eyeballs, mouth
// geometry, background photo) and the engine's avatar frame (engine/avatar_renderer.h):
// renders single poses, or a whole motion track frame by frame through the offscreen presenter
// with two frames in flight (no device wait per frame; each frame's readback overlaps the next
// frame's rendering).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/synth/motion_track.h"
#include "engine/avatar_renderer.h"
#include "engine/frames.h"
#include "engine/offscreen_presenter.h"
#include "kiosk/app/scene.h"

namespace likeness::engine {
class Context;
}

namespace likeness::app {

struct EyeballAsset {
  glm::vec3 centre{0.0f};  // model space, behind the eye opening
  float radius = 1.0f;
  RgbaImage texture;       // the eye seen from the front (engine/eyeball_pass.h)
};

struct AvatarAssets {
  mesh::Mesh mesh;                     // eyes and mouth cut open; uvs into face_texture
  std::optional<motion::Basis> basis;  // modes, then blend shapes (one named "blink" drives blinks)
  RgbaImage face_texture;
  std::vector<EyeballAsset> eyes;
  engine::MouthGeometry mouth;         // anchors index `mesh`'s vertices
  RgbaImage background;                // the photograph (may be empty: border colour)
  glm::vec2 background_lo{-1.0f}, background_hi{1.0f};  // model xy of its bottom-left, top-right corners
};

struct AvatarView {
  uint32_t width = 1280, height = 720;
  uint32_t samples = 4;
  engine::PostAntiAliasing aa = engine::PostAntiAliasing::None;  // after the composite (engine/fxaa_pass.h)
  engine::PhotoFit fit = engine::PhotoFit::Contain;
  glm::vec4 border{0.0f, 0.0f, 0.0f, 1.0f};  // letterbox bars
  float shading = 0.0f;  // 0: unlit (photographs); 1: Lambert preview of the bare prototype
  bool read_back = true;  // false: frames stay on the GPU (benchmarks of the render alone)
};

struct AvatarPose {
  std::span<const float> alphas;  // alpha_1..N (fewer: the rest are 0)
  float blink = 0.0f;             // 0 open .. 1 closed
  float gaze_yaw_degrees = 0.0f, gaze_pitch_degrees = 0.0f;  // avatar/synth/gaze.h's axes
};

// Frame `frame` of `track` as a pose; its alphas live in `alphas` (resized here), which must
// outlive the pose.
AvatarPose track_pose(const synth::MotionTrack& track, int frame, std::vector<float>& alphas);

// The engine's description of an avatar's face, eyeballs and mouth interior (shared by the photo
// view and the projection's face space), with the framing's depth range holding all three: the
// eyeballs lie behind the face's own depth range and would be clipped away. The caller adds the
// background and the framing's extent and fit.
engine::AvatarDesc face_parts_desc(const FaceScene& face, const AvatarAssets& assets);
// The "blink" blend shape's index among the basis's blend shapes, if it has one.
std::optional<uint32_t> blink_blend_shape(const std::optional<motion::Basis>& basis);

class AvatarScene {
 public:
  // Throws likeness::Error when the parts do not fit together (basis vs. mesh, anchors, sizes).
  AvatarScene(engine::Context& context, const AvatarAssets& assets, const AvatarView& view);
  ~AvatarScene();
  AvatarScene(const AvatarScene&) = delete;
  AvatarScene& operator=(const AvatarScene&) = delete;

  // One frame, rendered and read back (waits for it).
  RgbaImage render_frame(const AvatarPose& pose);

  // Every frame of `track` in order; sink(i, image) gets frame i while frame i + 1 renders.
  // Throws likeness::Error if the track has more modes than the basis.
  void render_track(const synth::MotionTrack& track, const std::function<void(int, RgbaImage&&)>& sink);

  // A new output size (a window resized); frames in flight keep their old targets until done.
  void resize(uint32_t width, uint32_t height);

  // Records and submits one frame without reading it back (waits only for the frame two back).
  void submit_frame(const AvatarPose& pose) { submit(pose); }

  // Renders one frame and hands it to `presenter` (a window's swapchain presenter made on
  // frames()) instead of the scene's own offscreen target. False when the presenter skipped the
  // frame (its swapchain being rebuilt, a minimised window).
  bool present_frame(const AvatarPose& pose, engine::Presenter& presenter);
  engine::FrameRing& frames() { return *frames_; }

  const engine::AvatarRenderer& renderer() const { return *renderer_; }
  bool has_blink() const { return blink_index_.has_value(); }

 private:
  // Records and submits one frame through `presenter` (default: the offscreen one); returns the
  // frame to read back, or nothing when the presenter skipped it.
  std::optional<engine::FrameContext> submit(const AvatarPose& pose, engine::Presenter* presenter = nullptr);
  RgbaImage read(const engine::FrameContext& frame);

  engine::Context& context_;
  FaceScene face_;
  AvatarView view_;
  std::optional<uint32_t> blink_index_;  // among the blend shapes
  std::vector<float> blend_weights_;
  std::unique_ptr<engine::AvatarRenderer> renderer_;  // destroyed after the frames finish
  std::unique_ptr<engine::FrameRing> frames_;
  std::unique_ptr<engine::OffscreenPresenter> presenter_;
};

}  // namespace likeness::app
