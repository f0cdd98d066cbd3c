#pragma once
// Fitting the prototype face to a photograph (paper, section 5.1) and carrying its motion model
// onto the fitted face (section 3, "facial motion transfer").
//
// The warp: a thin-plate spline f from the prototype's (x, y) (cm, y up) to photo pixels,
// interpolating the 38 feature points exactly. Depth is the prototype's: a photograph gives no
// depth, and the face pass renders orthographically from the front, so z only orders surfaces.
//
// Avatar coordinates: cm, origin at the photo's centre, x right, y up:
//   avatar(px, py) = ((px - W/2) s, (H/2 - py) s),   s = prototype IOD / photo IOD (cm per pixel)
// so a fitted face has the prototype's size and its rest pose projects onto the photo exactly.
//
// Motion transfer: a basis field psi on the prototype is a displacement per vertex; on the
// fitted face it becomes J(x) psi(x), J = d avatar / d prototype the warp's local Jacobian at
// the vertex (the first-order change of a small displacement carried through the warp, linear
// in alpha as eq. 1 needs). The prototype's fields are planar (dz = 0, the model is learned from
// 2D video); any z component is kept as it is, like the depth.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/motion/tps.h"
#include "avatar/photo/feature_points.h"

namespace likeness::photo {

struct PhotoFrame {
  uint32_t width = 0, height = 0;
  double cm_per_pixel = 1.0;

  Eigen::RowVector2d to_avatar(const Eigen::RowVector2d& px) const {
    return {(px.x() - 0.5 * width) * cm_per_pixel, (0.5 * height - px.y()) * cm_per_pixel};
  }
  Eigen::RowVector2d to_photo(const Eigen::RowVector2d& a) const {
    return {a.x() / cm_per_pixel + 0.5 * width, 0.5 * height - a.y() / cm_per_pixel};
  }
};

// The prototype's (x, y) at the 38 feature vertices (38 x 2, cm).
Eigen::MatrixX2d prototype_feature_xy(const mesh::Mesh& prototype);

// Inter-ocular distance from feature points: between the eyes' centres, each the mean of its
// four points (corners and lid middles).
double feature_iod(const Eigen::MatrixX2d& xy);

class PrototypeWarp {
 public:
  // `prototype`: the 468-vertex canonical face. Throws likeness::Error when the points are
  // degenerate (collinear, repeated) or give no inter-ocular distance.
  PrototypeWarp(const mesh::Mesh& prototype, const FeaturePoints& points);

  const PhotoFrame& frame() const { return frame_; }
  Eigen::RowVector2d to_photo(const Eigen::RowVector2d& prototype_xy) const;    // pixels
  Eigen::RowVector2d to_avatar(const Eigen::RowVector2d& prototype_xy) const;   // cm
  Eigen::Matrix2d avatar_jacobian(const Eigen::RowVector2d& prototype_xy) const;  // d avatar / d prototype

 private:
  PhotoFrame frame_;
  motion::ThinPlateSpline spline_;
};

struct FittedFace {
  mesh::Mesh mesh;                       // avatar coordinates; uv = photo position / size
  std::vector<Eigen::Matrix2d> jacobians;  // per vertex, d avatar / d prototype
};

// Warps every prototype vertex; the result keeps the prototype's triangles and sets, with the
// mouth and eye bridges cut (open_prototype: eyeballs and the mouth interior show through).
FittedFace fit_prototype(const mesh::Mesh& closed_prototype, const PrototypeWarp& warp);

// One V x 3 field carried through the per-vertex Jacobians.
Eigen::MatrixXd transfer_field(const Eigen::MatrixXd& field, const std::vector<Eigen::Matrix2d>& jacobians);

// Every field (modes and blend shapes) of a basis on the prototype, onto the fitted face.
motion::Basis transfer_basis(const motion::Basis& prototype_basis, const std::vector<Eigen::Matrix2d>& jacobians);

}  // namespace likeness::photo
