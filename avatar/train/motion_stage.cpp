#include "avatar/train/motion_stage.h"

#include <algorithm>

#include "avatar/common/error.h"
#include "avatar/motion/blink_shape.h"
#include "avatar/motion/landmark_map.h"
#include "avatar/motion/pca.h"
#include "avatar/motion/shape_align.h"

namespace likeness::train {
namespace {

using capture::FrameStatus;

constexpr int kRestFrames = 3;

bool usable(FrameStatus s) { return s != FrameStatus::kLost; }

// The similarity that puts the eye centres at (-0.5, 0) and (0.5, 0).
Eigen::Matrix2Xd to_eye_frame(const Eigen::Matrix2Xd& shape) {
  const Eigen::Vector2d right = shape.middleCols(36, 6).rowwise().mean();  // subject's right, image left
  const Eigen::Vector2d left = shape.middleCols(42, 6).rowwise().mean();
  Eigen::Matrix2Xd from(2, 2), to(2, 2);
  from << right, left;
  to << -0.5, 0.5, 0.0, 0.0;
  const int both[] = {0, 1};
  return motion::fit_similarity(from, to, both).apply(shape);
}

Eigen::VectorXd flatten(const Eigen::Matrix2Xd& s) { return Eigen::Map<const Eigen::VectorXd>(s.data(), s.size()); }

}  // namespace

double LandmarkModel::explained(int k) const {
  return total_variance > 0 ? variances.head(std::min<Eigen::Index>(k, variances.size())).sum() / total_variance : 0.0;
}

Eigen::Matrix2Xd frame_points(const capture::ClipTrack& track, int f) {
  const auto p = track.frame(f);
  Eigen::Matrix2Xd m(2, capture::kPointCount);
  for (int i = 0; i < capture::kPointCount; ++i) m.col(i) << p[size_t(2 * i)], p[size_t(2 * i + 1)];
  return m;
}

Eigen::Matrix2Xd normalise_frame(const Eigen::Matrix2Xd& pixels, const Eigen::Matrix2Xd& reference) {
  const auto& stable = motion::stable_landmarks();
  return motion::fit_similarity(pixels, reference, stable).apply(pixels);
}

Eigen::Matrix2Xd landmarks_from_alphas(const LandmarkModel& model, const Eigen::Matrix2Xd& rest,
                                       const Eigen::VectorXd& alphas) {
  const Eigen::VectorXd d = model.modes.leftCols(alphas.size()) * alphas;
  return rest + Eigen::Map<const Eigen::Matrix2Xd>(d.data(), 2, capture::kPointCount);
}

MotionStageResult run_motion_stage(const std::vector<ClipInput>& clips, const mesh::Mesh& prototype, int modes) {
  MotionStageResult result;
  // Generalised Procrustes: start from the first usable frame, align everything, average, repeat.
  Eigen::Matrix2Xd reference;
  for (const auto& c : clips)
    for (int f = 0; f < c.track.frame_count() && reference.size() == 0; ++f)
      if (usable(c.track.status[size_t(f)])) reference = to_eye_frame(frame_points(c.track, f));
  if (reference.size() == 0) throw Error("motion stage: no tracked frame in any clip");
  for (int iteration = 0; iteration < 3; ++iteration) {
    Eigen::Matrix2Xd sum = Eigen::Matrix2Xd::Zero(2, capture::kPointCount);
    size_t count = 0;
    for (const auto& c : clips)
      for (int f = 0; f < c.track.frame_count(); f += 5)  // every 5th frame is plenty for the mean
        if (usable(c.track.status[size_t(f)])) sum += normalise_frame(frame_points(c.track, f), reference), ++count;
    reference = to_eye_frame(sum / double(count));
  }
  result.landmarks.reference = reference;

  // Rest shapes and displacements.
  std::vector<Eigen::VectorXd> displacements;
  for (const auto& c : clips) {
    ClipMotion m;
    m.id = c.id;
    const int frames = c.track.frame_count();
    m.normalised.resize(size_t(frames));
    int first_valid = -1;
    for (int f = 0; f < frames; ++f)
      if (usable(c.track.status[size_t(f)])) {
        m.normalised[size_t(f)] = normalise_frame(frame_points(c.track, f), reference);
        if (first_valid < 0) first_valid = f;
      }
    if (first_valid < 0) continue;
    // Lost frames at the ends (gap filling covers the inside) hold their nearest usable frame.
    for (int f = 0; f < frames; ++f)
      if (!usable(c.track.status[size_t(f)])) {
        int g = f;
        while (g < frames && !usable(c.track.status[size_t(g)])) ++g;
        if (g == frames) g = f - 1;
        while (g >= 0 && !usable(c.track.status[size_t(g)])) --g;
        m.normalised[size_t(f)] = m.normalised[size_t(std::max(g, first_valid))];
        ++m.filled_frames;
      }
    int speech_start = frames;
    for (const auto& w : c.words)
      if (!w.is_silence()) {
        speech_start = capture::align_units_to_frame(w.start, c.track.fps);
        break;
      }
    // The first frames only: GRID speakers often move (breathe, part the lips) during the long
    // leading silence, and a rest averaged over all of it is not a rest. Three frames (120 ms)
    // average out tracker jitter; never past one frame before the first word.
    const int rest_end = std::clamp(std::min(speech_start - 1, kRestFrames), 1, frames);
    Eigen::Matrix2Xd rest = Eigen::Matrix2Xd::Zero(2, capture::kPointCount);
    for (int f = 0; f < rest_end; ++f) rest += m.normalised[size_t(f)];
    m.rest = rest / double(rest_end);
    for (int f = 0; f < frames; ++f)
      if (usable(c.track.status[size_t(f)])) displacements.push_back(flatten(m.normalised[size_t(f)] - m.rest));
    result.clips.push_back(std::move(m));
  }
  if (displacements.size() < size_t(modes) + 1) throw Error("motion stage: too few tracked frames for PCA");

  Eigen::MatrixXd samples(long(displacements.size()), 2 * capture::kPointCount);
  for (size_t i = 0; i < displacements.size(); ++i) samples.row(long(i)) = displacements[i].transpose();
  const motion::Pca pca = motion::fit_pca(samples, modes, /*center=*/false);
  result.landmarks.modes = pca.modes;
  result.landmarks.variances = pca.variances;
  result.landmarks.total_variance = pca.total_variance;
  result.frames_used = displacements.size();

  for (auto& m : result.clips) {
    m.alphas.resize(long(m.normalised.size()), modes);
    for (size_t f = 0; f < m.normalised.size(); ++f)
      m.alphas.row(long(f)) = (pca.modes.transpose() * flatten(m.normalised[f] - m.rest)).transpose();
  }

  // The modes on the prototype surface, then the blink.
  const motion::LandmarkToMesh to_mesh(prototype);
  auto& basis = result.basis;
  basis.vertex_count = static_cast<uint32_t>(prototype.vertex_count());
  basis.mode_count = static_cast<uint32_t>(modes);
  basis.blend_shape_count = 1;
  const auto add_field = [&](const Eigen::MatrixXd& field, const std::string& name) {
    basis.names.push_back(name);
    for (Eigen::Index v = 0; v < field.rows(); ++v)
      for (int k = 0; k < 3; ++k) basis.fields_xyz.push_back(static_cast<float>(field(v, k)));
  };
  for (int k = 0; k < modes; ++k) {
    const Eigen::VectorXd mode = pca.modes.col(k);
    add_field(to_mesh.field(Eigen::Map<const Eigen::Matrix2Xd>(mode.data(), 2, capture::kPointCount)),
              "mode" + std::to_string(k + 1));
  }
  add_field(motion::blink_key_shape(prototype), "blink");
  return result;
}

}  // namespace likeness::train
