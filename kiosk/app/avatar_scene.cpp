#include "kiosk/app/avatar_scene.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "avatar/common/error.h"
#include "engine/context.h"

namespace likeness::app {

engine::AvatarDesc face_parts_desc(const FaceScene& face, const AvatarAssets& assets) {
  engine::AvatarDesc desc;
  desc.model = &face.model;
  desc.mesh = face.mesh;
  desc.face_texture = {assets.face_texture.width, assets.face_texture.height, assets.face_texture.pixels};
  for (const EyeballAsset& eye : assets.eyes)
    desc.eyes.push_back({eye.centre, eye.radius, eye.texture.width, eye.texture.height, eye.texture.pixels});
  desc.mouth = assets.mouth;
  float z_lo = face.bounds_lo.z, z_hi = face.bounds_hi.z;
  for (const EyeballAsset& eye : assets.eyes) {
    z_lo = std::min(z_lo, eye.centre.z - eye.radius);
    z_hi = std::max(z_hi, eye.centre.z + eye.radius);
  }
  for (const engine::MouthVertex& v : assets.mouth.vertices) {
    z_lo = std::min(z_lo, v.position.z);
    z_hi = std::max(z_hi, v.position.z);
  }
  desc.framing.z_lo = z_lo;
  desc.framing.z_hi = z_hi;
  return desc;
}

std::optional<uint32_t> blink_blend_shape(const std::optional<motion::Basis>& basis) {
  if (basis)
    for (uint32_t b = 0; b < basis->blend_shape_count; ++b)
      if (basis->names[basis->mode_count + b] == "blink") return b;
  return std::nullopt;
}

AvatarScene::AvatarScene(engine::Context& context, const AvatarAssets& assets, const AvatarView& view)
    : context_(context), face_(make_face_scene(assets.mesh, assets.basis)), view_(view),
      blink_index_(blink_blend_shape(assets.basis)) {
  blend_weights_.assign(face_.model.blend_shape_count, 0.0f);

  engine::AvatarDesc desc = face_parts_desc(face_, assets);
  desc.background = {assets.background.width, assets.background.height, assets.background.pixels};
  desc.framing.lo = assets.background_lo;
  desc.framing.hi = assets.background_hi;
  desc.framing.fit = view.fit;
  desc.post_aa = view.aa;

  engine::RenderSettings settings;
  settings.width = view.width;
  settings.height = view.height;
  settings.samples = view.samples;
  settings.clear_color = view.border;
  try {
    renderer_ = std::make_unique<engine::AvatarRenderer>(context, desc, settings);
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("avatar: ") + e.what());
  }
  frames_ = std::make_unique<engine::FrameRing>(context);
  presenter_ = std::make_unique<engine::OffscreenPresenter>(context, *frames_, view.read_back);
}

AvatarScene::~AvatarScene() {
  presenter_.reset();
  frames_.reset();  // waits for this scene's frames in flight
}

std::optional<engine::FrameContext> AvatarScene::submit(const AvatarPose& pose, engine::Presenter* presenter) {
  if (pose.alphas.size() > face_.model.mode_count)
    throw Error(std::to_string(pose.alphas.size()) + " alphas given but the basis has " +
                std::to_string(face_.model.mode_count) + " modes");
  if (blink_index_) blend_weights_[*blink_index_] = std::clamp(pose.blink, 0.0f, 1.0f);
  engine::AvatarFrameInput input;
  input.mode_weights = pose.alphas;
  input.blend_weights = blend_weights_;
  input.gaze = {pose.gaze_yaw_degrees, pose.gaze_pitch_degrees};
  input.light.w = view_.shading;
  engine::Presenter& out = presenter != nullptr ? *presenter : *presenter_;
  engine::FrameContext& frame = frames_->begin();
  const bool drawn = out.begin_frame(frame);
  if (drawn) {
    renderer_->record(frame.cmd, input);
    out.record_handoff(frame, renderer_->output());
  }
  frames_->submit(out.submit_waits(frame), out.submit_signals(frame));
  out.end_frame(frame);
  if (!drawn) return std::nullopt;
  return frame;  // a copy: the slot's context is reused two frames on
}

bool AvatarScene::present_frame(const AvatarPose& pose, engine::Presenter& presenter) {
  return submit(pose, &presenter).has_value();
}

RgbaImage AvatarScene::read(const engine::FrameContext& frame) {
  engine::Pixels pixels = presenter_->read(frame);
  RgbaImage image;
  image.width = pixels.width;
  image.height = pixels.height;
  image.pixels = std::move(pixels.rgba);
  return image;
}

void AvatarScene::resize(uint32_t width, uint32_t height) {
  try {
    renderer_->resize(width, height, *frames_);
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("avatar: ") + e.what());
  }
  view_.width = width;
  view_.height = height;
}

AvatarPose track_pose(const synth::MotionTrack& track, int frame, std::vector<float>& alphas) {
  alphas.resize(size_t(track.modes()));
  for (int k = 0; k < track.modes(); ++k) alphas[size_t(k)] = static_cast<float>(track.alphas(frame, k));
  AvatarPose pose;
  pose.alphas = alphas;
  pose.blink = static_cast<float>(track.blink[size_t(frame)]);
  pose.gaze_yaw_degrees = static_cast<float>(track.gaze[size_t(frame)].yaw);
  pose.gaze_pitch_degrees = static_cast<float>(track.gaze[size_t(frame)].pitch);
  return pose;
}

RgbaImage AvatarScene::render_frame(const AvatarPose& pose) { return read(*submit(pose)); }

void AvatarScene::render_track(const synth::MotionTrack& track, const std::function<void(int, RgbaImage&&)>& sink) {
  if (track.modes() > int(face_.model.mode_count))
    throw Error("the motion track has " + std::to_string(track.modes()) + " modes but the basis has " +
                std::to_string(face_.model.mode_count));
  std::vector<float> alphas;
  std::optional<engine::FrameContext> pending;
  for (int i = 0; i < track.frames(); ++i) {
    const engine::FrameContext submitted = *submit(track_pose(track, i, alphas));  // offscreen never skips
    // Frame i is queued; now read frame i - 1 (its slot is reused only when frame i + 1 begins).
    if (pending) sink(i - 1, read(*pending));
    pending = submitted;
  }
  if (pending) sink(track.frames() - 1, read(*pending));
}

}  // namespace likeness::app
