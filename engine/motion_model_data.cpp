#include "engine/motion_model_data.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "shared/motion_params.h"

namespace likeness::engine {

void validate_motion_model(const MotionModelData& m) {
  if (m.vertex_count == 0) throw std::invalid_argument("motion model has no vertices");
  if (m.mode_count > LIKENESS_MAX_MOTION_MODES)
    throw std::invalid_argument("motion model has " + std::to_string(m.mode_count) + " modes; at most " +
                                std::to_string(LIKENESS_MAX_MOTION_MODES) + " are supported");
  if (m.blend_shape_count > LIKENESS_MAX_BLEND_SHAPES)
    throw std::invalid_argument("motion model has " + std::to_string(m.blend_shape_count) +
                                " blend shapes; at most " + std::to_string(LIKENESS_MAX_BLEND_SHAPES));
  if (m.base_xyz.size() != size_t(m.vertex_count) * 3)
    throw std::invalid_argument("motion model base has " + std::to_string(m.base_xyz.size()) +
                                " values, expected 3 x " + std::to_string(m.vertex_count));
  if (m.fields_xyz.size() != size_t(m.field_count()) * 3 * m.vertex_count)
    throw std::invalid_argument("motion model fields have " + std::to_string(m.fields_xyz.size()) +
                                " values, expected " + std::to_string(m.field_count()) + " x 3 x " +
                                std::to_string(m.vertex_count));
  for (float v : m.base_xyz)
    if (!std::isfinite(v)) throw std::invalid_argument("motion model base has a non-finite value");
  for (float v : m.fields_xyz)
    if (!std::isfinite(v)) throw std::invalid_argument("motion model fields have a non-finite value");
}

std::vector<double> evaluate_motion_reference(const MotionModelData& m, std::span<const float> mode_weights,
                                              std::span<const float> blend_weights) {
  const Eigen::Index rows = Eigen::Index(m.vertex_count) * 3;
  const Eigen::Index cols = m.field_count();
  const Eigen::Map<const Eigen::VectorXf> base(m.base_xyz.data(), rows);
  // Field-major storage is a column-major (3V x F) matrix: each column is one field.
  const Eigen::Map<const Eigen::MatrixXf> fields(m.fields_xyz.data(), rows, cols);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(cols);
  for (uint32_t k = 0; k < m.mode_count && k < mode_weights.size(); ++k) w[k] = mode_weights[k];
  for (uint32_t b = 0; b < m.blend_shape_count && b < blend_weights.size(); ++b)
    w[m.mode_count + b] = blend_weights[b];
  const Eigen::VectorXd result = base.cast<double>() + fields.cast<double>() * w;
  return {result.data(), result.data() + result.size()};
}

}  // namespace likeness::engine
