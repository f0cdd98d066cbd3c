#include "avatar/train/rest_offset.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "avatar/common/error.h"
#include "avatar/speech/phone_set.h"

namespace likeness::train {

Eigen::VectorXd photo_coordinates(const LandmarkModel& model, const Eigen::Matrix2Xd& normalised) {
  if (normalised.cols() != model.reference.cols())
    throw Error("rest offset: the shape has " + std::to_string(normalised.cols()) + " points, the model " +
                std::to_string(model.reference.cols()));
  const Eigen::Matrix2Xd d = normalised - model.reference;
  return model.modes.transpose() * Eigen::Map<const Eigen::VectorXd>(d.data(), d.size());
}

RestOffsetModel fit_rest_offset(const std::vector<RestOffsetSample>& samples, double ridge) {
  if (samples.empty()) throw Error("rest offset: no training clip");
  const Eigen::Index n = samples.front().photo.size();
  if (Eigen::Index(samples.size()) < n + 2)
    throw Error("rest offset: " + std::to_string(samples.size()) + " training clips for " + std::to_string(n) +
                " modes (at least " + std::to_string(n + 2) + " needed)");
  Eigen::MatrixXd x(Eigen::Index(samples.size()), n + 1), y(Eigen::Index(samples.size()), n);
  std::vector<Eigen::Index> settled;  // the samples that measured a settling
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    if (s.photo.size() != n || s.offset.size() != n || (s.settle.size() != 0 && s.settle.size() != n))
      throw Error("rest offset: samples of unequal sizes");
    if (!s.photo.allFinite() || !s.offset.allFinite() || !s.settle.allFinite())
      throw Error("rest offset: training sample " + std::to_string(i + 1) + " is not finite");
    x.row(Eigen::Index(i)) << s.photo.transpose(), 1.0;
    y.row(Eigen::Index(i)) = s.offset.transpose();
    if (s.settle.size() == n) settled.push_back(Eigen::Index(i));
  }
  RestOffsetModel m;
  m.photo_mean = x.leftCols(n).colwise().mean().transpose();
  m.photo_sd = ((x.leftCols(n).rowwise() - m.photo_mean.transpose()).array().square().colwise().mean().sqrt())
                   .transpose();
  for (Eigen::Index k = 0; k < n; ++k)
    if (!(m.photo_sd[k] > 0)) throw Error("rest offset: mode " + std::to_string(k + 1) + " does not vary over the photographs");
  // Shrink in units of each coordinate's spread, so the ridge means the same for every mode.
  const auto solve = [&](const Eigen::MatrixXd& xs, const Eigen::MatrixXd& ys) {
    Eigen::MatrixXd normal = xs.transpose() * xs;
    for (Eigen::Index k = 0; k < n; ++k) normal(k, k) += ridge * double(xs.rows()) * m.photo_sd[k] * m.photo_sd[k];
    return Eigen::MatrixXd(normal.ldlt().solve(xs.transpose() * ys));
  };
  m.weights = solve(x, y);
  // The settling from the samples that measured one, when there are enough for a fit.
  if (Eigen::Index(settled.size()) >= n + 2) {
    Eigen::MatrixXd xs(Eigen::Index(settled.size()), n + 1), ys(Eigen::Index(settled.size()), n);
    for (size_t j = 0; j < settled.size(); ++j) {
      xs.row(Eigen::Index(j)) = x.row(settled[j]);
      ys.row(Eigen::Index(j)) = samples[size_t(settled[j])].settle.transpose();
    }
    m.settle_weights = solve(xs, ys);
  }
  return m;
}

double settle_weight(const speech::PhoneTiming& timing, double t) {
  const auto spoken = [](const speech::TimedPhone& p) { return p.phone != speech::kSilence; };
  const auto first = std::find_if(timing.phones.begin(), timing.phones.end(), spoken);
  if (first == timing.phones.end()) return 0.0;
  const auto last = std::find_if(timing.phones.rbegin(), timing.phones.rend(), spoken);
  const double start = first->start, end = last->end;
  if (t <= start) return 0.0;
  if (t >= end) return 1.0;
  return (t - start) / (end - start);
}

std::optional<RestOffsetPrediction> predict_rest_offset(const RestOffsetModel& model, const Eigen::VectorXd& photo) {
  const Eigen::Index n = model.modes();
  if (photo.size() != n)
    throw Error("rest offset: " + std::to_string(photo.size()) + " photo coordinates for a model of " +
                std::to_string(n) + " modes");
  for (Eigen::Index k = 0; k < n; ++k)
    if (!(std::abs(photo[k] - model.photo_mean[k]) <= model.max_z * model.photo_sd[k])) return std::nullopt;
  Eigen::VectorXd row(n + 1);
  row << photo, 1.0;
  RestOffsetPrediction out;
  out.offset = model.weights.transpose() * row;
  out.settle = model.settle_weights.size() ? Eigen::VectorXd(model.settle_weights.transpose() * row) : Eigen::VectorXd::Zero(n);
  return out;
}

}  // namespace likeness::train
