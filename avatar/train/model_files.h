#pragma once
// Files of the motion stage (versioned text; loads validate and throw likeness::Error naming the
// file, the line and the cause; saves are atomic):
//
//   likeness-landmarks 1          the landmark-space motion model (for evaluation and reports)
//   points 68
//   modes N
//   total_variance T
//   variances v1 ... vN
//   reference                     68 lines "x y": the normalised reference shape (IOD = 1, y down)
//   mode K                        N blocks of 68 lines "dx dy" (unit vectors over all 136 values)
//
//   likeness-alphas 1             per-frame motion parameters of the training clips
//   modes N
//   clips C
//   clip ID FRAMES                C blocks of FRAMES lines of N numbers
//
//   likeness-rest-offset 2        the photograph's expression undone (rest_offset.h; 1 still read)
//   modes N
//   max_z Z                       photographs beyond Z standard deviations are left as they are
//   photo_mean m1 ... mN
//   photo_sd s1 ... sN
//   fitted_to HEX                 files_fingerprint of the models it was fitted against
//   weights                       N + 1 lines of N numbers: a row per photo coordinate, then the constant
//   settle_weights                (version 2) N + 1 lines of N numbers, the same shape: the settling
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/train/motion_stage.h"
#include "avatar/train/rest_offset.h"

namespace likeness::train {

void save_landmark_model(const LandmarkModel& model, const std::filesystem::path& path);
LandmarkModel load_landmark_model(const std::filesystem::path& path);

struct ClipAlphas {
  std::string id;
  Eigen::MatrixXd alphas;  // frames x N
};
void save_alphas(const std::vector<ClipAlphas>& clips, int modes, const std::filesystem::path& path);
std::vector<ClipAlphas> load_alphas(const std::filesystem::path& path);

// 16 hex digits of a 64-bit FNV-1a hash over the files' contents in order (a missing file
// counts as a marker of its own, so "no corrections" differs from any table). Throws
// likeness::Error when a file exists but cannot be read.
std::string files_fingerprint(const std::vector<std::filesystem::path>& files);

void save_rest_offset(const RestOffsetModel& model, const std::filesystem::path& path);
RestOffsetModel load_rest_offset(const std::filesystem::path& path);

}  // namespace likeness::train
