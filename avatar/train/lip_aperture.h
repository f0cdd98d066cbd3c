#pragma once
// The inner-lip opening that a sequence of motion parameters gives, through the landmark-space
// motion model (landmarks.txt): what `likeness plot` draws and what a renderer's mouth should
// follow. Same measure as capture::inner_lip_opening on a real track (IOD units).
#include <vector>

#include <Eigen/Core>

#include "avatar/train/motion_stage.h"

namespace likeness::train {

// One value per row of `alphas` (frames x N, N = the model's modes), the shape being
// rest + sum_k alpha_k mode_k. Throws likeness::Error when N or rest's size does not match.
std::vector<double> lip_aperture(const LandmarkModel& model, const Eigen::Matrix2Xd& rest, const Eigen::MatrixXd& alphas);

}  // namespace likeness::train
