#include "avatar/motion/landmark_map.h"

#include <algorithm>
#include <cmath>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh_ops.h"
#include "avatar/motion/tps.h"

namespace likeness::motion {
namespace {

std::array<uint32_t, kLandmarkCount> build_table() {
  std::array<uint32_t, kLandmarkCount> t{};
  const auto& jaw = mesh::prototype_contours().jaw;  // 21 vertices, 234 -> 152 -> 454
  const auto last = static_cast<long>(jaw.size()) - 1;
  for (int i = 0; i <= 16; ++i) {
    // Symmetric sampling: the left half rounds from the left end, the right half from the right.
    const long j = i <= 8 ? std::lround(i * double(last) / 16.0) : last - std::lround((16 - i) * double(last) / 16.0);
    t[size_t(i)] = jaw[size_t(j)];
  }
  const uint32_t rest[] = {70,  63,  105, 66,  107, 336, 296, 334, 293, 300,           // brows 17..26
                           168, 197, 5,   4,   98,  97,  2,   326, 327,                // nose 27..35
                           33,  160, 158, 133, 153, 144, 362, 385, 387, 263, 373, 380,  // eyes 36..47
                           61,  40,  37,  0,   267, 270, 291, 321, 314, 17,  84,  91,   // outer lips
                           78,  81,  13,  311, 308, 402, 14,  178};                     // inner lips
  for (size_t i = 0; i < std::size(rest); ++i) t[17 + i] = rest[i];
  return t;
}

Eigen::RowVector2d centre_of(const mesh::Mesh& m, const std::vector<uint32_t>& loop) {
  Eigen::RowVector2d c = Eigen::RowVector2d::Zero();
  for (uint32_t v : loop) c += Eigen::RowVector2d(m.positions[v].x, m.positions[v].y);
  return c / double(loop.size());
}

}  // namespace

const std::array<uint32_t, kLandmarkCount>& ibug68_to_prototype() {
  static const auto table = build_table();
  return table;
}

const std::array<int, 13>& stable_landmarks() {
  static const std::array<int, 13> points{27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 39, 42, 45};
  return points;
}

double prototype_iod(const mesh::Mesh& prototype) {
  if (prototype.vertex_count() != 468) throw Error("the prototype must be the 468-vertex canonical face");
  const auto& c = mesh::prototype_contours();
  return (centre_of(prototype, c.left_eye_lids) - centre_of(prototype, c.right_eye_lids)).norm();
}

LandmarkToMesh::LandmarkToMesh(const mesh::Mesh& prototype) : iod_(prototype_iod(prototype)) {
  const auto n = static_cast<Eigen::Index>(prototype.vertex_count());
  vertex_xy_.resize(n, 2);
  for (Eigen::Index v = 0; v < n; ++v) vertex_xy_.row(v) << prototype.positions[v].x, prototype.positions[v].y;
  // Controls: the 68 landmark vertices, plus the silhouette above the brows held still (the
  // skull is rigid once head motion is removed; without them the spline's affine part would
  // stretch the forehead whenever the jaw moves).
  std::vector<uint32_t> anchors;
  float brow_top = -1e9f;
  for (int i = 17; i <= 26; ++i) brow_top = std::max(brow_top, prototype.positions[ibug68_to_prototype()[size_t(i)]].y);
  for (uint32_t v : mesh::prototype_contours().silhouette)
    if (prototype.positions[v].y > brow_top) anchors.push_back(v);
  const auto controls = static_cast<Eigen::Index>(kLandmarkCount + anchors.size());
  Eigen::MatrixX2d centres(controls, 2);
  for (int i = 0; i < kLandmarkCount; ++i) centres.row(i) = vertex_xy_.row(ibug68_to_prototype()[size_t(i)]);
  for (size_t a = 0; a < anchors.size(); ++a) centres.row(kLandmarkCount + long(a)) = vertex_xy_.row(anchors[a]);
  // The spline is linear in its control values: fit it once to unit impulses at the landmarks
  // (the anchors' values are always zero) and keep the V x 68 matrix.
  Eigen::MatrixXd impulses = Eigen::MatrixXd::Zero(controls, kLandmarkCount);
  impulses.topRows(kLandmarkCount).setIdentity();
  const ThinPlateSpline basis(centres, impulses);
  kernel_map_ = basis.evaluate(vertex_xy_);
}

Eigen::MatrixXd LandmarkToMesh::field(const Eigen::Matrix2Xd& d) const {
  if (d.cols() != kLandmarkCount) throw Error("a landmark displacement needs 68 points");
  Eigen::MatrixXd control(kLandmarkCount, 2);
  control.col(0) = d.row(0).transpose() * iod_;
  control.col(1) = -d.row(1).transpose() * iod_;  // image y runs down, mesh y up
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(vertex_xy_.rows(), 3);
  out.leftCols(2) = kernel_map_ * control;
  return out;
}

}  // namespace likeness::motion
