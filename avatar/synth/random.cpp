#include "avatar/synth/random.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace likeness::synth {

double Random::uniform() {
  const std::uint64_t high = engine_() >> 5;  // 27 bits
  const std::uint64_t low = engine_() >> 6;   // 26 bits
  return static_cast<double>((high << 26) | low) * 0x1.0p-53;
}

double Random::exponential(double mean) { return -mean * std::log(uniform_open_low()); }

double Random::normal(double mean, double stddev) {
  const double radius = std::sqrt(-2.0 * std::log(uniform_open_low()));
  return mean + stddev * radius * std::cos(2.0 * std::numbers::pi * uniform());
}

int Random::categorical(const double* weights, int count) {
  assert(count > 0);
  double total = 0.0;
  for (int i = 0; i < count; ++i) total += weights[i];
  assert(total > 0.0);
  const double u = uniform() * total;
  double cumulative = 0.0;
  for (int i = 0; i < count; ++i) {
    cumulative += weights[i];
    if (u < cumulative) return i;
  }
  return count - 1;  // u within rounding of the total
}

}  // namespace likeness::synth
