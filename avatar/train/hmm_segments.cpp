#include "avatar/train/hmm_segments.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace likeness::train {

Eigen::MatrixXd upsample_frames(const Eigen::MatrixXd& frames, int factor) {
  if (factor < 1) throw std::invalid_argument("upsampling factor must be >= 1");
  const Eigen::Index t = frames.rows();
  if (t <= 1 || factor == 1) return frames;
  Eigen::MatrixXd out((t - 1) * factor + 1, frames.cols());
  const auto row = [&](Eigen::Index i) { return frames.row(std::clamp<Eigen::Index>(i, 0, t - 1)); };
  for (Eigen::Index i = 0; i + 1 < t; ++i) {
    const auto p0 = row(i - 1), p1 = row(i), p2 = row(i + 1), p3 = row(i + 2);
    for (int k = 0; k < factor; ++k) {
      const double s = double(k) / factor, s2 = s * s, s3 = s2 * s;
      // Catmull-Rom basis (tension 0.5): passes through p1 at s = 0 and p2 at s = 1.
      out.row(i * factor + k) = 0.5 * ((2.0 * p1) + (-p0 + p2) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s2 +
                                       (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * s3);
    }
  }
  out.row(out.rows() - 1) = frames.row(t - 1);
  return out;
}

std::vector<hmm::Utterance> phone_segments(const std::string& id, const Eigen::MatrixXd& features, double fps,
                                           const speech::PhoneTiming& timing, const std::vector<std::string>& models) {
  if (models.size() != timing.phones.size()) throw std::invalid_argument("one model name per phone is needed");
  std::vector<hmm::Utterance> out;
  const auto frames = static_cast<long long>(features.rows());
  for (size_t i = 0; i < timing.phones.size(); ++i) {
    const long long a = std::clamp<long long>(std::llround(timing.phones[i].start * fps), 0, frames);
    const long long b = std::clamp<long long>(std::llround(timing.phones[i].end * fps), 0, frames);
    if (b <= a) continue;
    hmm::Utterance u;
    u.id = id + "#" + std::to_string(i);
    u.observations = features.middleRows(a, b - a);
    u.models = {models[i]};
    out.push_back(std::move(u));
  }
  return out;
}

}  // namespace likeness::train
