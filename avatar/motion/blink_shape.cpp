#include "avatar/motion/blink_shape.h"

#include <cmath>
#include <limits>

#include "avatar/mesh/mesh_ops.h"

namespace likeness::motion {
namespace {

constexpr double kUpperTravel = 0.9;   // the upper lid stops 10% short of the lower one...
constexpr double kLowerTravel = 0.1;   // ...which rises by 10%: they meet
constexpr double kFalloffCm = 0.5;     // skin above the lid follows within about this distance
constexpr double kReachCm = 1.5;       // beyond this nothing moves

// The lid list is upper lid (corner, ..., corner) then lower lid interior, as mesh_ops builds it.
void add_eye(const mesh::Mesh& m, const std::vector<uint32_t>& lids, Eigen::MatrixXd& out) {
  const size_t half = lids.size() / 2;  // 16 -> upper 0..8 (with corners), lower 9..15 reversed
  std::vector<uint32_t> upper(lids.begin(), lids.begin() + static_cast<long>(half) + 1);
  std::vector<uint32_t> lower;
  lower.push_back(upper.back());
  for (size_t i = half + 1; i < lids.size(); ++i) lower.push_back(lids[i]);
  lower.push_back(upper.front());
  std::reverse(lower.begin(), lower.end());  // now corner-to-corner in the same order as upper
  const auto xy = [&](uint32_t v) { return Eigen::Vector2d(m.positions[v].x, m.positions[v].y); };

  Eigen::MatrixXd lid = Eigen::MatrixXd::Zero(long(m.vertex_count()), 2);
  std::vector<bool> is_lid(m.vertex_count(), false);
  for (size_t i = 0; i < upper.size(); ++i) {
    is_lid[upper[i]] = is_lid[lower[i]] = true;
    if (i == 0 || i + 1 == upper.size()) continue;  // the corners stay
    const Eigen::Vector2d gap = xy(lower[i]) - xy(upper[i]);
    lid.row(upper[i]) = kUpperTravel * gap.transpose();
    lid.row(lower[i]) = -kLowerTravel * gap.transpose();
  }
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    if (is_lid[v]) {
      out.row(v).head<2>() += lid.row(v);
      continue;
    }
    // Skin above the eye follows the nearest upper-lid vertex, fading with distance.
    double best = std::numeric_limits<double>::infinity();
    uint32_t nearest = upper[1];
    for (size_t i = 1; i + 1 < upper.size(); ++i) {
      const double d = (xy(v) - xy(upper[i])).norm();
      if (d < best) best = d, nearest = upper[i];
    }
    if (best > kReachCm || m.positions[v].y < m.positions[nearest].y) continue;
    out.row(v).head<2>() += 0.5 * std::exp(-(best / kFalloffCm) * (best / kFalloffCm)) * lid.row(nearest);
  }
}

}  // namespace

Eigen::MatrixXd blink_key_shape(const mesh::Mesh& prototype) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(long(prototype.vertex_count()), 3);
  add_eye(prototype, mesh::prototype_contours().left_eye_lids, out);
  add_eye(prototype, mesh::prototype_contours().right_eye_lids, out);
  return out;
}

}  // namespace likeness::motion
