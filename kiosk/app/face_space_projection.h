#pragma once
// The avatar projected onto the engraved glass face: each frame the animated face, its eyeballs
// (turned by the gaze) and its mouth interior are drawn in face space (the rest surface's texture
// coordinates, engine::AvatarRenderer::record_face_space)
// and sampled through the calibrated warp map (engine/warp_pass.h) into the projector's image.
// The map comes from calib/ (calib::bake_warp_map / load_warp_map) as plain floats, so this
// glue does not depend on the calibration's file formats.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "engine/avatar_renderer.h"
#include "engine/frames.h"
#include "engine/offscreen_presenter.h"
#include "engine/warp_pass.h"
#include "kiosk/app/avatar_scene.h"

namespace likeness::app {

struct ProjectionView {
  uint32_t face_space_size = 1024;  // face space is square: uv [0, 1]^2
  float shading = 0.0f;             // as AvatarView::shading
  bool read_back = true;
};

class FaceSpaceProjection {
 public:
  // `map` is copied. Throws likeness::Error when the avatar's parts do not fit together or the
  // map is not usable (its size against its data or the device).
  FaceSpaceProjection(engine::Context& context, const AvatarAssets& assets, engine::WarpMapView map,
                      const ProjectionView& view = {});
  ~FaceSpaceProjection();
  FaceSpaceProjection(const FaceSpaceProjection&) = delete;
  FaceSpaceProjection& operator=(const FaceSpaceProjection&) = delete;

  // One projector frame, rendered and read back (waits for it).
  RgbaImage render_frame(const AvatarPose& pose);
  // Every frame of `track`; sink(i, image) gets frame i while frame i + 1 renders.
  void render_track(const synth::MotionTrack& track, const std::function<void(int, RgbaImage&&)>& sink);
  // One frame handed to `presenter` (a window's, made on frames()); false when it skipped it.
  bool present_frame(const AvatarPose& pose, engine::Presenter& presenter);

  engine::FrameRing& frames() { return *frames_; }
  uint32_t width() const { return map_width_; }
  uint32_t height() const { return map_height_; }

 private:
  std::optional<engine::FrameContext> submit(const AvatarPose& pose, engine::Presenter* presenter);
  RgbaImage read(const engine::FrameContext& frame);

  FaceScene face_;
  ProjectionView view_;
  std::optional<uint32_t> blink_index_;
  std::vector<float> blend_weights_;
  std::vector<float> map_uvm_;
  uint32_t map_width_ = 0, map_height_ = 0;
  std::unique_ptr<engine::AvatarRenderer> renderer_;
  std::unique_ptr<engine::Uploader> uploader_;
  std::unique_ptr<engine::WarpPass> warp_;
  std::unique_ptr<engine::FrameRing> frames_;
  std::unique_ptr<engine::OffscreenPresenter> presenter_;
};

}  // namespace likeness::app
