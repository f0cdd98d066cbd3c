#pragma once
// Motion models with known content, for GPU-vs-CPU checks and benchmarks.
#include <cstdint>
#include <random>
#include <vector>

#include "engine/motion_model_data.h"

namespace likeness::test {

// Positions in [-10, 10]^3, fields in [-1, 1]^3, from a fixed seed.
inline engine::MotionModelData random_motion_model(uint32_t vertices, uint32_t modes, uint32_t blends,
                                                   uint32_t seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> position(-10.0f, 10.0f), field(-1.0f, 1.0f);
  engine::MotionModelData m;
  m.vertex_count = vertices;
  m.mode_count = modes;
  m.blend_shape_count = blends;
  m.base_xyz.resize(size_t(vertices) * 3);
  for (auto& v : m.base_xyz) v = position(rng);
  m.fields_xyz.resize(size_t(modes + blends) * vertices * 3);
  for (auto& v : m.fields_xyz) v = field(rng);
  return m;
}

inline std::vector<float> random_weights(uint32_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> w(-2.0f, 2.0f);
  std::vector<float> weights(count);
  for (auto& x : weights) x = w(rng);
  return weights;
}

}  // namespace likeness::test
