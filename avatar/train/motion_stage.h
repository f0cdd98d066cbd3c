#pragma once
// Stage 2 of `likeness train`: from tracked landmarks to the paper's motion model.
//  1. rigid head motion removed: each frame's stable points (nose, eye corners) are aligned by a
//     similarity to a reference shape found by generalised Procrustes, in units of the
//     inter-ocular distance (IOD = 1, eye centres at (-0.5, 0) and (0.5, 0), image y down);
//  2. per clip, the rest shape: the mean aligned shape over the leading silence (before the first
//     word), which also absorbs per-clip pose offsets;
//  3. PCA of the displacements from rest, uncentred so that alpha = 0 is the rest face, to N modes;
//  4. each mode carried onto the prototype mesh as a basis field psi_k (landmark_map.h), plus the
//     blink key shape as a blend shape;
//  5. alpha_t per frame of every clip (projection of its displacement).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/capture/clip_track.h"
#include "avatar/capture/grid_corpus.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"

namespace likeness::train {

struct ClipInput {
  std::string id;
  capture::ClipTrack track;
  std::vector<capture::AlignedWord> words;
};

struct LandmarkModel {
  Eigen::Matrix2Xd reference;  // 2 x 68, normalised
  Eigen::MatrixXd modes;       // 136 x N, orthonormal; rows x0 y0 x1 y1 ...
  Eigen::VectorXd variances;   // N
  double total_variance = 0.0;
  double explained(int k) const;
};

struct ClipMotion {
  std::string id;
  Eigen::Matrix2Xd rest;           // 2 x 68 normalised rest shape of this clip
  Eigen::MatrixXd alphas;          // frames x N
  std::vector<Eigen::Matrix2Xd> normalised;  // per frame, 2 x 68 (kept for eval and the report)
  int filled_frames = 0;           // frames still lost after gap filling, held from a neighbour
};

struct MotionStageResult {
  LandmarkModel landmarks;
  motion::Basis basis;  // N modes + 1 blend shape ("blink"), on the prototype's vertices
  std::vector<ClipMotion> clips;
  size_t frames_used = 0;
};

// Frame f of a track as 2 x 68 pixels.
Eigen::Matrix2Xd frame_points(const capture::ClipTrack& track, int f);

// Normalises one frame (2 x 68 pixels) onto `reference` by its stable points.
Eigen::Matrix2Xd normalise_frame(const Eigen::Matrix2Xd& pixels, const Eigen::Matrix2Xd& reference);

// Throws likeness::Error when there is no usable frame at all.
MotionStageResult run_motion_stage(const std::vector<ClipInput>& clips, const mesh::Mesh& prototype, int modes);

// Maps alphas back to landmarks: rest + sum_k alpha_k mode_k (2 x 68, normalised units).
Eigen::Matrix2Xd landmarks_from_alphas(const LandmarkModel& model, const Eigen::Matrix2Xd& rest,
                                       const Eigen::VectorXd& alphas);

}  // namespace likeness::train
