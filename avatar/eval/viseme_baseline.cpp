#include "avatar/eval/viseme_baseline.h"

#include <algorithm>
#include <cmath>

#include "avatar/common/error.h"
#include "avatar/hmm/phones.h"

namespace likeness::eval {

VisemeTargets::VisemeTargets(const hmm::ModelSet& monophones, int modes) : modes_(modes) {
  if (modes < 1 || monophones.dim < modes)
    throw Error("viseme targets: the set has " + std::to_string(monophones.dim) + " dimensions, fewer than " +
                std::to_string(modes) + " modes");
  std::map<std::string, std::pair<Eigen::VectorXd, double>, std::less<>> sums;
  for (const auto& [name, model] : monophones.hmms) {
    if (name.find_first_of("-+") != std::string::npos) continue;  // a triphone
    const std::string base = hmm::base_phone(name);
    auto& [sum, weight] = sums.try_emplace(base, Eigen::VectorXd::Zero(modes), 0.0).first->second;
    for (int s : model.states) {
      const hmm::State& state = monophones.states[size_t(s)];
      // A state that saw no frame in the last pass still has a trained mean; give it a token
      // weight so such a phone gets a target at all.
      const double w = std::max(state.occupancy, 1e-6);
      sum += w * state.mean.head(modes);
      weight += w;
    }
  }
  for (auto& [base, entry] : sums)
    if (entry.second > 0) targets_.emplace(base, entry.first / entry.second);
  if (!targets_.contains(hmm::kSilence)) throw Error("viseme targets: the monophone set has no SIL model");
}

std::string VisemeTargets::source(std::string_view phone) const {
  if (phone == hmm::kSilence) return std::string(hmm::kSilence);
  for (const std::string& step : hmm::backoff_chain(phone)) {
    const std::string base = step == hmm::kSilence ? step : hmm::base_phone(step);
    if (targets_.contains(base)) return base;
  }
  return std::string(hmm::kSilence);  // every chain ends at SIL, which the constructor checked
}

const Eigen::VectorXd& VisemeTargets::target(std::string_view phone) const {
  return targets_.find(source(phone))->second;
}

Eigen::MatrixXd viseme_trajectory(const VisemeTargets& targets, const speech::PhoneTiming& timing, double fps,
                                  int frames) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(std::max(frames, 0), targets.modes());
  if (timing.phones.empty() || frames <= 0) return out;
  std::vector<double> centres;
  std::vector<const Eigen::VectorXd*> keys;
  for (const auto& p : timing.phones) {
    centres.push_back(0.5 * (p.start + p.end));
    keys.push_back(&targets.target(p.phone));
  }
  size_t next = 0;  // the first centre after t
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    while (next < centres.size() && centres[next] <= t) ++next;
    if (next == 0) {
      out.row(f) = keys.front()->transpose();
    } else if (next == centres.size()) {
      out.row(f) = keys.back()->transpose();
    } else {
      const double a = centres[next - 1], b = centres[next];
      const double w = b > a ? (t - a) / (b - a) : 1.0;
      out.row(f) = ((1 - w) * *keys[next - 1] + w * *keys[next]).transpose();
    }
  }
  return out;
}

}  // namespace likeness::eval
