#pragma once
// Planted truth for the synthesis tests: a monophone set over N = 2 motion parameters
// (D = 6: alpha, delta, delta-delta) with known static means, zero dynamic means and known
// variances; two phones (B and AA1, 2 states each) and SIL (3 states), and a timing over them.
#include <Eigen/Core>
#include <string>

#include "avatar/hmm/model_set.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::synth::testing {

// Variances per stream: static sd 0.2; the dynamic ones (v0 / v1 = 4^2, v0 / v2 = 4^4) make the
// trajectory settle on a step of the means with a decay length of about 4.6 frames at 25 fps
// (185 ms, a coarticulation time; the Euler-Lagrange equation (c - mu) / v0 - c'' / v1 +
// c'''' / v2 = 0 has roots of modulus 1/4 at +-30 degrees), short against the 30-frame long
// states and long against the 2-frame regression window (the regime in which rate scaling
// holds, trajectory.h).
inline constexpr double kStaticVar = 0.04, kDeltaVar = kStaticVar / 16.0, kDeltaDeltaVar = kStaticVar / 256.0;

inline void plant(hmm::ModelSet& set, const std::string& model, int position, double a1, double a2) {
  hmm::State& s = set.states[static_cast<size_t>(set.hmm(model).states[static_cast<size_t>(position)])];
  s.mean = Eigen::VectorXd::Zero(6);
  s.mean[0] = a1, s.mean[1] = a2;
  s.variance.resize(6);
  s.variance << kStaticVar, kStaticVar, kDeltaVar, kDeltaVar, kDeltaDeltaVar, kDeltaDeltaVar;
}

inline hmm::ModelSet planted_set() {
  hmm::ModelSet set;
  set.dim = 6;
  set.variance_floor = Eigen::VectorXd::Constant(6, 1e-6);
  hmm::add_model(set, "B", hmm::left_to_right_transitions(2, 0.8));  // equal states
  Eigen::MatrixXd aa = hmm::left_to_right_transitions(2, 0.7);
  aa(2, 2) = 0.85, aa(2, 3) = 0.15;                                  // unequal: 7/3 vs 17/3
  hmm::add_model(set, "AA1", aa);
  hmm::add_model(set, "SIL", hmm::left_to_right_transitions(3, 0.6));
  plant(set, "SIL", 0, 0.0, 0.0);
  plant(set, "SIL", 1, 0.0, 0.0);
  plant(set, "SIL", 2, 0.0, 0.0);
  plant(set, "B", 0, 1.0, -1.0);
  plant(set, "B", 1, 2.0, 0.0);
  plant(set, "AA1", 0, -1.0, 2.0);
  plant(set, "AA1", 1, 0.0, 1.0);
  hmm::validate(set, "planted set");
  return set;
}

// SIL 0-1.2, B 1.2-3.6, AA1 3.6-6.0, SIL 6.0-7.2: SIL states of 0.4 s, B's of 1.2 s, AA1's of
// 0.7 and 1.7 s (10 to 42 frames at 25 fps).
inline speech::PhoneTiming planted_timing() {
  speech::PhoneTiming t;
  t.phones = {{"SIL", 0, 0.0, 1.2}, {"B", 0, 1.2, 3.6}, {"AA", 1, 3.6, 6.0}, {"SIL", 0, 6.0, 7.2}};
  t.duration = 7.2;
  return t;
}

}  // namespace likeness::synth::testing
