#pragma once
// The motion model as the engine consumes it: the prototype (or fitted) surface x(u) sampled at
// mesh vertices, and F fields psi (N motion modes followed by B blend shapes) at the same
// vertices. Plain arrays so that engine/ stays independent of the avatar's file formats.
#include <cstdint>
#include <span>
#include <vector>

namespace likeness::engine {

struct MotionModelData {
  uint32_t vertex_count = 0;
  uint32_t mode_count = 0;         // N <= 16
  uint32_t blend_shape_count = 0;  // B <= 4
  std::vector<float> base_xyz;     // 3 * vertex_count
  std::vector<float> fields_xyz;   // (N + B) * 3 * vertex_count, field-major

  uint32_t field_count() const { return mode_count + blend_shape_count; }
};

// Throws std::invalid_argument naming the inconsistency (sizes, limits, non-finite values).
void validate_motion_model(const MotionModelData& model);

// CPU reference of equation 1 plus blend shapes, in double precision (Eigen). Returns xyz per
// vertex. `mode_weights` may be shorter than mode_count (missing alphas are 0), likewise blends.
std::vector<double> evaluate_motion_reference(const MotionModelData& model, std::span<const float> mode_weights,
                                              std::span<const float> blend_weights);

}  // namespace likeness::engine
