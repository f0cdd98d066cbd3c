#pragma once
// Log-domain arithmetic for forward-backward and Viterbi. Probabilities of 75-frame, 27-dimension
// utterances underflow any scaling-free linear computation, so everything stays in logs; the
// graphs have two or three arcs per state, so the cost of log-add is small.
#include <cmath>
#include <limits>

namespace likeness::hmm {

inline constexpr double kLogZero = -std::numeric_limits<double>::infinity();

// log(exp(a) + exp(b)) without overflow; exact when either side is log(0).
inline double log_add(double a, double b) {
  if (a < b) std::swap(a, b);
  if (b == kLogZero) return a;
  return a + std::log1p(std::exp(b - a));
}

// log of a probability that may be 0 (structural zeros of a transition matrix).
inline double safe_log(double p) { return p > 0.0 ? std::log(p) : kLogZero; }

}  // namespace likeness::hmm
