#include "avatar/hmm/durations.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace likeness::hmm {

std::vector<double> state_durations(std::span<const double> loops, double phone_duration) {
  if (!(phone_duration >= 0.0) || !std::isfinite(phone_duration))
    throw std::invalid_argument("state durations: phone duration must be finite and >= 0");
  if (loops.empty()) throw std::invalid_argument("state durations: no states");
  std::vector<double> mean(loops.size());
  double total = 0.0;
  for (size_t i = 0; i < loops.size(); ++i) {
    if (!(loops[i] >= 0.0 && loops[i] < 1.0))
      throw std::invalid_argument("state durations: self-loop " + std::to_string(loops[i]) + " is not in [0, 1)");
    mean[i] = loops[i] / (1.0 - loops[i]);
    total += mean[i];
  }
  std::vector<double> out(loops.size());
  for (size_t i = 0; i < loops.size(); ++i)
    out[i] = total > 0.0 ? phone_duration * mean[i] / total : phone_duration / static_cast<double>(loops.size());
  return out;
}

std::pair<double, double> two_state_durations(double p11, double p22, double phone_duration) {
  const double loops[2] = {p11, p22};
  const std::vector<double> d = state_durations(loops, phone_duration);
  return {d[0], d[1]};
}

std::vector<double> self_loops(const Eigen::MatrixXd& transitions) {
  std::vector<double> out;
  for (Eigen::Index i = 1; i + 1 < transitions.rows(); ++i) out.push_back(transitions(i, i));
  return out;
}

}  // namespace likeness::hmm
