// The thin-plate fit of the prototype and the motion transfer, from planted truth.
#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "avatar/mesh/mesh.h"
#include "avatar/mesh/mesh_ops.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/face_fit.h"
#include "avatar/photo/image_extension.h"

namespace likeness::photo {
namespace {

const mesh::Mesh& prototype() {
  static const mesh::Mesh m = mesh::load_mesh(mesh::prototype_mesh_path());
  return m;
}

// Points that the prototype maps onto by a known map `f` (prototype cm -> pixels).
template <typename F>
FeaturePoints points_from(F f, uint32_t w, uint32_t h) {
  FeaturePoints p;
  p.image_width = w;
  p.image_height = h;
  p.source = "manual";
  const Eigen::MatrixX2d xy = prototype_feature_xy(prototype());
  for (int i = 0; i < kFeatureCount; ++i) p.xy.row(i) = f(Eigen::RowVector2d(xy.row(i)));
  return p;
}

TEST(PrototypeWarp, RecoversAPlantedThinPlateWarp) {
  // A planted spline over the 38 prototype feature points: random kernel weights (projected to
  // satisfy the side conditions) plus an affine part that scales to pixels and flips y.
  const Eigen::MatrixX2d c = prototype_feature_xy(prototype());
  Eigen::MatrixXd p(kFeatureCount, 3);
  p << Eigen::VectorXd::Ones(kFeatureCount), c;
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 0.4);
  Eigen::MatrixXd w(kFeatureCount, 2);
  for (int i = 0; i < w.size(); ++i) w(i) = normal(rng);
  w -= p * (p.transpose() * p).ldlt().solve(p.transpose() * w);
  Eigen::Matrix<double, 3, 2> a;
  a << 256.0, 240.0, 14.0, 0.8, -0.5, -15.0;
  const auto planted = [&](const Eigen::RowVector2d& q) {
    Eigen::RowVector2d out = a.row(0) + q.x() * a.row(1) + q.y() * a.row(2);
    for (int i = 0; i < kFeatureCount; ++i) {
      const double r2 = (q - c.row(i)).squaredNorm();
      if (r2 > 0) out += 0.5 * r2 * std::log(r2) * w.row(i);
    }
    return out;
  };
  const PrototypeWarp warp(prototype(), points_from(planted, 512, 512));
  double worst = 0, bend = 0;
  for (const glm::vec3& v : prototype().positions) {
    const Eigen::RowVector2d q(v.x, v.y);
    worst = std::max(worst, (warp.to_photo(q) - planted(q)).norm());
    bend = std::max(bend, (planted(q) - (a.row(0) + q.x() * a.row(1) + q.y() * a.row(2))).norm());
  }
  EXPECT_LT(worst, 1e-6) << "pixels, over all 468 vertices";
  EXPECT_GT(bend, 2.0) << "the planted warp must bend by pixels, or the test proves nothing";
  // The Jacobian matches finite differences of the warp.
  const Eigen::RowVector2d q(1.3, -2.1);
  const double h = 1e-5;
  Eigen::Matrix2d numeric;
  numeric.col(0) = ((warp.to_avatar(q + Eigen::RowVector2d(h, 0)) - warp.to_avatar(q - Eigen::RowVector2d(h, 0))) / (2 * h)).transpose();
  numeric.col(1) = ((warp.to_avatar(q + Eigen::RowVector2d(0, h)) - warp.to_avatar(q - Eigen::RowVector2d(0, h))) / (2 * h)).transpose();
  EXPECT_LT((warp.avatar_jacobian(q) - numeric).cwiseAbs().maxCoeff(), 1e-6);
}

// The map under which the avatar coordinates equal the prototype's: pixels = avatar^-1(x).
FeaturePoints identity_points(double cm_per_pixel, uint32_t w, uint32_t h) {
  PhotoFrame frame{w, h, cm_per_pixel};
  return points_from([&](const Eigen::RowVector2d& q) { return frame.to_photo(q); }, w, h);
}

motion::Basis committed_basis() {
  return motion::load_basis(std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
}

TEST(MotionTransfer, IdentityWarpGivesTheOriginalBasis) {
  // The prototype's IOD / the points' IOD sets cm_per_pixel: with points = prototype / 0.05
  // the frame's scale is 0.05 and avatar == prototype.
  const PrototypeWarp warp(prototype(), identity_points(0.05, 800, 800));
  ASSERT_NEAR(warp.frame().cm_per_pixel, 0.05, 1e-12);
  const FittedFace fitted = fit_prototype(prototype(), warp);
  double position_error = 0;
  for (size_t v = 0; v < prototype().vertex_count(); ++v)
    position_error = std::max(position_error, double(glm::length(fitted.mesh.positions[v] - prototype().positions[v])));
  EXPECT_LT(position_error, 1e-5);
  const motion::Basis original = committed_basis();
  const motion::Basis moved = transfer_basis(original, fitted.jacobians);
  ASSERT_EQ(moved.fields_xyz.size(), original.fields_xyz.size());
  double diff = 0, largest = 0;
  for (size_t i = 0; i < original.fields_xyz.size(); ++i) {
    diff = std::max(diff, double(std::abs(moved.fields_xyz[i] - original.fields_xyz[i])));
    largest = std::max(largest, double(std::abs(original.fields_xyz[i])));
  }
  EXPECT_LT(diff, 1e-6 * largest);
  EXPECT_GT(largest, 0.01);
  // Negative control: a warp that stretches x by 1.5 stretches the fields' x by 1.5.
  const PhotoFrame frame{800, 800, 0.05};
  const PrototypeWarp stretched(prototype(), points_from([&](const Eigen::RowVector2d& q) {
                                  return frame.to_photo(Eigen::RowVector2d(1.5 * q.x(), q.y()));
                                }, 800, 800));
  const motion::Basis wide = transfer_basis(original, fit_prototype(prototype(), stretched).jacobians);
  // The frame's scale changes with the IOD (1.5 x wider in pixels): x is kept, y shrinks by 1/1.5.
  const double s = stretched.frame().cm_per_pixel / 0.05;
  EXPECT_NEAR(s, 1.0 / 1.5, 1e-3);
  for (size_t i = 0; i < 300; i += 3) {
    EXPECT_NEAR(wide.fields_xyz[i], original.fields_xyz[i] * 1.5 * s, 1e-5);
    EXPECT_NEAR(wide.fields_xyz[i + 1], original.fields_xyz[i + 1] * s, 1e-5);
  }
}

TEST(ImageExtension, CoversThePhotoExactlyAndFallsOffToZero) {
  const PrototypeWarp warp(prototype(), identity_points(0.03, 900, 700));
  FittedFace fitted = fit_prototype(prototype(), warp);
  double face_area = 0;
  const auto area = [&](const std::array<uint32_t, 3>& t) {
    const glm::vec3 &a = fitted.mesh.positions[t[0]], &b = fitted.mesh.positions[t[1]], &c = fitted.mesh.positions[t[2]];
    return 0.5 * double((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  };
  // The closed face's area (the bridges cut by open_prototype cover the eye and mouth holes).
  {
    const PrototypeWarp w2(prototype(), identity_points(0.03, 900, 700));
    mesh::Mesh closed = prototype();
    for (auto& v : closed.positions) {
      const Eigen::RowVector2d a = w2.to_avatar(Eigen::RowVector2d(v.x, v.y));
      v.x = float(a.x());
      v.y = float(a.y());
    }
    for (const auto& t : closed.triangles) {
      const glm::vec3 &a = closed.positions[t[0]], &b = closed.positions[t[1]], &c = closed.positions[t[2]];
      face_area += 0.5 * double((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    }
  }
  const size_t face_triangles = fitted.mesh.triangles.size();
  const ImageExtension ext = extend_over_image(fitted.mesh, warp.frame(), 0.6);
  double added_area = 0;
  for (size_t t = face_triangles; t < fitted.mesh.triangles.size(); ++t) {
    const double a = area(fitted.mesh.triangles[t]);
    EXPECT_GT(a, 0.0) << "triangle " << t << " is not counter-clockwise";
    added_area += a;
  }
  const double photo_area = 900 * 700 * 0.03 * 0.03;
  EXPECT_NEAR(face_area + added_area, photo_area, 1e-4 * photo_area) << "no gap, no overlap";
  // Every vertex lies in the photo; the border does not move; motion is continuous at the
  // silhouette and falls monotonically along each ray.
  for (size_t k = 0; k < ext.follows.size(); ++k) {
    const glm::vec3& p = fitted.mesh.positions[ext.face_vertex_count + k];
    EXPECT_LE(std::abs(p.x), 450 * 0.03 + 1e-4);
    EXPECT_LE(std::abs(p.y), 350 * 0.03 + 1e-4);
    const bool on_border = std::abs(std::abs(p.x) - 450 * 0.03) < 1e-4 || std::abs(std::abs(p.y) - 350 * 0.03) < 1e-4;
    if (on_border) {
      EXPECT_EQ(ext.weight[k], 0.0f);
    }
    EXPECT_GE(ext.weight[k], 0.0f);
    EXPECT_LE(ext.weight[k], 1.0f);
  }
  Eigen::MatrixXd field = Eigen::MatrixXd::Zero(ext.face_vertex_count, 3);
  field.col(1).setConstant(-1.0);
  const Eigen::MatrixXd extended = extend_field(field, ext);
  EXPECT_GT(extended(ext.face_vertex_count, 1), -1.0);
  EXPECT_LT(extended(ext.face_vertex_count, 1), -0.9) << "the first ring moves almost with the face";
  mesh::validate_mesh(fitted.mesh, "extended");
}

}  // namespace
}  // namespace likeness::photo
