#include "avatar/train/lip_aperture.h"

#include <string>

#include "avatar/capture/face_measures.h"
#include "avatar/common/error.h"

namespace likeness::train {

std::vector<double> lip_aperture(const LandmarkModel& model, const Eigen::Matrix2Xd& rest, const Eigen::MatrixXd& alphas) {
  if (alphas.cols() != model.modes.cols())
    throw Error("lip aperture: " + std::to_string(alphas.cols()) + " motion parameters but the landmark model has " +
                std::to_string(model.modes.cols()) + " modes");
  if (rest.cols() != model.reference.cols())
    throw Error("lip aperture: a rest shape of " + std::to_string(rest.cols()) + " points for a model of " +
                std::to_string(model.reference.cols()));
  std::vector<double> opening(size_t(alphas.rows()));
  std::vector<float> xy(size_t(2 * rest.cols()));
  for (Eigen::Index f = 0; f < alphas.rows(); ++f) {
    const Eigen::Matrix2Xd shape = landmarks_from_alphas(model, rest, alphas.row(f).transpose());
    for (Eigen::Index i = 0; i < shape.size(); ++i) xy[size_t(i)] = float(shape.data()[i]);  // x0 y0 x1 y1 ...
    opening[size_t(f)] = capture::inner_lip_opening(xy);
  }
  return opening;
}

}  // namespace likeness::train
