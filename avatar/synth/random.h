#pragma once
// Seeded draws that give the same numbers with every standard library: std::mt19937 is specified
// bit for bit, but std::uniform_real_distribution, std::exponential_distribution and
// std::normal_distribution are not (libstdc++ and libc++ differ), and a motion track must be
// reproducible from its seed wherever it is made. So the distributions are written here, on top
// of the raw 32-bit outputs of the engine.
#include <cstdint>
#include <random>

namespace likeness::synth {

class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}

  // Uniform in [0, 1): 53 random bits from two engine outputs.
  double uniform();
  // Uniform in (0, 1]: safe under a logarithm.
  double uniform_open_low() { return 1.0 - uniform(); }
  // Exponential with the given mean (inverse CDF).
  double exponential(double mean);
  // Normal by Box-Muller (one value per call; the second value is discarded for simplicity).
  double normal(double mean, double stddev);
  // Index i with probability weights[i] / sum(weights); weights >= 0, sum > 0.
  int categorical(const double* weights, int count);

 private:
  std::mt19937 engine_;
};

}  // namespace likeness::synth
