#pragma once
// State durations from a phone duration (paper, section 4, equation 2): the time of a phone is
// shared among its HMM states in proportion to their mean durations p_ii / (1 - p_ii), as the
// paper states in words. For two states that is
//
//   t1 = d1 / (d1 + d2) t_n = (p11 - p11 p22) / (p11 + p22 - 2 p11 p22) t_n,   t2 = t_n - t1,
//
// with d_i = p_ii / (1 - p_ii). The printed equation 2 has "p11 + p22 - p11 p22" in the
// denominator, which makes t1 + t2 differ from t_n (e.g. p11 = p22 = 0.5 gives 2/3 t_n); we
// follow the proportionality the text states, which is what the typo'd form approximates.
// When every p_ii is 0 the mean durations are all 0 and the time is shared equally.
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace likeness::hmm {

// Throws std::invalid_argument when a probability is outside [0, 1) or the duration negative.
std::pair<double, double> two_state_durations(double p11, double p22, double phone_duration);

// n states, the same rule.
std::vector<double> state_durations(std::span<const double> self_loops, double phone_duration);

// Self-loop probabilities a(i, i), i = 1..n, of an HTK-style (n+2) x (n+2) matrix.
std::vector<double> self_loops(const Eigen::MatrixXd& transitions);

}  // namespace likeness::hmm
