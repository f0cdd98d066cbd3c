#include "avatar/photo/face_fit.h"

#include <cmath>

#include "avatar/common/error.h"
#include "avatar/mesh/mesh_ops.h"

namespace likeness::photo {
namespace {

// Rows of the four points of each eye in the feature order.
constexpr int kRightEye[4] = {15, 16, 17, 18};
constexpr int kLeftEye[4] = {19, 20, 21, 22};

Eigen::RowVector2d mean_of(const Eigen::MatrixX2d& xy, const int (&rows)[4]) {
  Eigen::RowVector2d c = Eigen::RowVector2d::Zero();
  for (int r : rows) c += xy.row(r);
  return c / 4.0;
}

motion::ThinPlateSpline make_spline(const mesh::Mesh& prototype, const FeaturePoints& points) {
  if (prototype.vertex_count() != 468) throw Error("the prototype must be the 468-vertex canonical face");
  return motion::ThinPlateSpline(prototype_feature_xy(prototype), Eigen::MatrixXd(points.xy));
}

}  // namespace

Eigen::MatrixX2d prototype_feature_xy(const mesh::Mesh& prototype) {
  Eigen::MatrixX2d xy(kFeatureCount, 2);
  for (int i = 0; i < kFeatureCount; ++i) {
    const glm::vec3& p = prototype.positions.at(feature_definitions()[size_t(i)].prototype_vertex);
    xy.row(i) << double(p.x), double(p.y);
  }
  return xy;
}

double feature_iod(const Eigen::MatrixX2d& xy) { return (mean_of(xy, kLeftEye) - mean_of(xy, kRightEye)).norm(); }

PrototypeWarp::PrototypeWarp(const mesh::Mesh& prototype, const FeaturePoints& points)
    : spline_(make_spline(prototype, points)) {
  const double photo_iod = feature_iod(points.xy);
  if (!(photo_iod > 1.0)) throw Error("the feature points put both eyes at the same place");
  // The eyes must be the right way round: the subject's right eye is on the image's left.
  if (mean_of(points.xy, kRightEye).x() >= mean_of(points.xy, kLeftEye).x())
    throw Error("the feature points have the right eye to the right of the left eye (mirrored or swapped)");
  frame_.width = points.image_width;
  frame_.height = points.image_height;
  frame_.cm_per_pixel = feature_iod(prototype_feature_xy(prototype)) / photo_iod;
}

Eigen::RowVector2d PrototypeWarp::to_photo(const Eigen::RowVector2d& prototype_xy) const {
  return spline_(prototype_xy);
}

Eigen::RowVector2d PrototypeWarp::to_avatar(const Eigen::RowVector2d& prototype_xy) const {
  return frame_.to_avatar(to_photo(prototype_xy));
}

Eigen::Matrix2d PrototypeWarp::avatar_jacobian(const Eigen::RowVector2d& prototype_xy) const {
  // gradient() is 2 x 2 with rows d/dx, d/dy: the transposed Jacobian of the pixel map. The
  // avatar map then scales by s and flips y.
  const Eigen::Matrix2d pixel_jacobian = spline_.gradient(prototype_xy).transpose();
  const Eigen::Matrix2d to_avatar = Eigen::Vector2d(frame_.cm_per_pixel, -frame_.cm_per_pixel).asDiagonal();
  return to_avatar * pixel_jacobian;
}

FittedFace fit_prototype(const mesh::Mesh& closed_prototype, const PrototypeWarp& warp) {
  FittedFace out;
  out.mesh = mesh::open_prototype(closed_prototype);
  const PhotoFrame& frame = warp.frame();
  out.jacobians.resize(out.mesh.vertex_count());
  for (size_t v = 0; v < out.mesh.vertex_count(); ++v) {
    glm::vec3& p = out.mesh.positions[v];
    const Eigen::RowVector2d xy(double(p.x), double(p.y));
    const Eigen::RowVector2d px = warp.to_photo(xy);
    const Eigen::RowVector2d a = frame.to_avatar(px);
    p = glm::vec3(float(a.x()), float(a.y()), p.z);
    out.mesh.uvs[v] = glm::vec2(float(px.x() / frame.width), float(px.y() / frame.height));
    out.jacobians[v] = warp.avatar_jacobian(xy);
  }
  return out;
}

Eigen::MatrixXd transfer_field(const Eigen::MatrixXd& field, const std::vector<Eigen::Matrix2d>& jacobians) {
  if (field.rows() != Eigen::Index(jacobians.size()) || field.cols() != 3)
    throw Error("a field to transfer must be V x 3 with one Jacobian per vertex");
  Eigen::MatrixXd out(field.rows(), 3);
  for (Eigen::Index v = 0; v < field.rows(); ++v) {
    out.block<1, 2>(v, 0) = (jacobians[size_t(v)] * field.block<1, 2>(v, 0).transpose()).transpose();
    out(v, 2) = field(v, 2);
  }
  return out;
}

motion::Basis transfer_basis(const motion::Basis& prototype_basis, const std::vector<Eigen::Matrix2d>& jacobians) {
  if (prototype_basis.vertex_count != jacobians.size())
    throw Error("the basis has " + std::to_string(prototype_basis.vertex_count) + " vertices but the fitted face " +
                std::to_string(jacobians.size()));
  motion::Basis out = prototype_basis;
  const size_t v_count = prototype_basis.vertex_count;
  for (size_t f = 0; f < prototype_basis.field_count(); ++f) {
    for (size_t v = 0; v < v_count; ++v) {
      const size_t at = (f * v_count + v) * 3;
      const Eigen::Vector2d d(double(prototype_basis.fields_xyz[at]), double(prototype_basis.fields_xyz[at + 1]));
      const Eigen::Vector2d t = jacobians[v] * d;
      out.fields_xyz[at] = float(t.x());
      out.fields_xyz[at + 1] = float(t.y());
    }
  }
  return out;
}

}  // namespace likeness::photo
