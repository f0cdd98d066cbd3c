#include "kiosk/app/face_space_projection.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "avatar/common/error.h"
#include "engine/context.h"

namespace likeness::app {

FaceSpaceProjection::FaceSpaceProjection(engine::Context& context, const AvatarAssets& assets, engine::WarpMapView map,
                                         const ProjectionView& view)
    : face_(make_face_scene(assets.mesh, assets.basis)), view_(view), blink_index_(blink_blend_shape(assets.basis)) {
  blend_weights_.assign(face_.model.blend_shape_count, 0.0f);
  map_uvm_.assign(map.uvm.begin(), map.uvm.end());
  map_width_ = map.width;
  map_height_ = map.height;

  // Face space gets the face, the eyeballs and the mouth interior; the photo is the renderer's
  // other pass (its ordinary output, unused here, stays a minimal 16x16).
  // The depth range holds the eyeballs and the mouth interior too (face_parts_desc).
  engine::AvatarDesc desc = face_parts_desc(face_, assets);
  desc.framing.lo = glm::vec2(face_.bounds_lo);
  desc.framing.hi = glm::vec2(face_.bounds_hi);
  desc.framing.fit = engine::PhotoFit::Contain;
  engine::RenderSettings settings;
  settings.width = settings.height = 16;
  settings.samples = 1;
  try {
    renderer_ = std::make_unique<engine::AvatarRenderer>(context, desc, settings);
    renderer_->create_face_space(view.face_space_size);
    uploader_ = std::make_unique<engine::Uploader>(context);
    warp_ = std::make_unique<engine::WarpPass>(context, *uploader_, engine::WarpMapView{map_width_, map_height_, map_uvm_},
                                               renderer_->face_space());
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("projection: ") + e.what());
  }
  frames_ = std::make_unique<engine::FrameRing>(context);
  presenter_ = std::make_unique<engine::OffscreenPresenter>(context, *frames_, view.read_back);
}

FaceSpaceProjection::~FaceSpaceProjection() {
  presenter_.reset();
  frames_.reset();  // waits for the frames in flight
}

std::optional<engine::FrameContext> FaceSpaceProjection::submit(const AvatarPose& pose, engine::Presenter* presenter) {
  if (pose.alphas.size() > face_.model.mode_count)
    throw Error(std::to_string(pose.alphas.size()) + " alphas given but the basis has " +
                std::to_string(face_.model.mode_count) + " modes");
  if (blink_index_) blend_weights_[*blink_index_] = std::clamp(pose.blink, 0.0f, 1.0f);
  engine::AvatarFrameInput input;
  input.mode_weights = pose.alphas;
  input.blend_weights = blend_weights_;
  input.light.w = view_.shading;
  input.gaze = {pose.gaze_yaw_degrees, pose.gaze_pitch_degrees};
  engine::Presenter& out = presenter != nullptr ? *presenter : *presenter_;
  engine::FrameContext& frame = frames_->begin();
  const bool drawn = out.begin_frame(frame);
  if (drawn) {
    renderer_->record_face_space(frame.cmd, input);
    warp_->record(frame.cmd);
    out.record_handoff(frame, warp_->output());
  }
  frames_->submit(out.submit_waits(frame), out.submit_signals(frame));
  out.end_frame(frame);
  if (!drawn) return std::nullopt;
  return frame;
}

RgbaImage FaceSpaceProjection::read(const engine::FrameContext& frame) {
  engine::Pixels pixels = presenter_->read(frame);
  RgbaImage image;
  image.width = pixels.width;
  image.height = pixels.height;
  image.pixels = std::move(pixels.rgba);
  return image;
}

RgbaImage FaceSpaceProjection::render_frame(const AvatarPose& pose) { return read(*submit(pose, nullptr)); }

bool FaceSpaceProjection::present_frame(const AvatarPose& pose, engine::Presenter& presenter) {
  return submit(pose, &presenter).has_value();
}

void FaceSpaceProjection::render_track(const synth::MotionTrack& track,
                                       const std::function<void(int, RgbaImage&&)>& sink) {
  if (track.modes() > int(face_.model.mode_count))
    throw Error("the motion track has " + std::to_string(track.modes()) + " modes but the basis has " +
                std::to_string(face_.model.mode_count));
  std::vector<float> alphas;
  std::optional<engine::FrameContext> pending;
  for (int i = 0; i < track.frames(); ++i) {
    const engine::FrameContext submitted = *submit(track_pose(track, i, alphas), nullptr);
    if (pending) sink(i - 1, read(*pending));
    pending = submitted;
  }
  if (pending) sink(track.frames() - 1, read(*pending));
}

}  // namespace likeness::app
