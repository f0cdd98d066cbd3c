// Refraction and projection against hand-worked cases and Snell's law itself.
#include <cmath>

#include <gtest/gtest.h>

#include "calib/refraction.h"

namespace likeness::calib {
namespace {

TEST(Refraction, EntryPointObeysSnellsLaw) {
  GlassFront glass;
  const Vec3 eye(300, -120, 700), x(15, 40, -65);
  const Vec3 q = entry_point(glass, eye, x);
  EXPECT_NEAR(glass.depth(q), 0.0, 1e-9);
  const Vec3 in = (q - eye).normalized(), out = (x - q).normalized();
  const double sin_in = in.cross(glass.normal).norm(), sin_out = out.cross(glass.normal).norm();
  EXPECT_NEAR(sin_in, glass.index * sin_out, 1e-9);
  // The refracted direction from the vector form agrees with the entry point's path.
  EXPECT_LT((refract_into(glass, in) - out).norm(), 1e-9);
  // Eye, entry point, target and the normal are coplanar.
  EXPECT_NEAR((q - eye).dot(glass.normal.cross(x - eye).normalized()), 0.0, 1e-6);
}

TEST(Refraction, ApparentDepthIsDepthOverIndex) {
  GlassFront glass;
  const Vec3 a = apparent_point(glass, Vec3(3, 4, -76));
  EXPECT_NEAR(a.z(), -50.0, 1e-12);
  EXPECT_EQ(a.x(), 3);
  // Along the normal the exact path and the apparent point are seen in the same pixel.
  Device d;
  d.intrinsics = {640, 400, 1000, 1000, 320, 200};
  d.pose = Pose::look_at(Vec3(0, 0, 600), Vec3(0, 0, -50), Vec3::UnitY());
  Vec2 p1, p2;
  ASSERT_TRUE(project_through_glass(d, glass, Vec3(0, 0, -80), p1));
  ASSERT_TRUE(d.project(apparent_point(glass, Vec3(0, 0, -80)), p2));
  EXPECT_LT((p1 - p2).norm(), 1e-9);
  // Off axis they differ: the paraxial model is an approximation.
  ASSERT_TRUE(project_through_glass(d, glass, Vec3(70, 60, -100), p1));
  ASSERT_TRUE(d.project(apparent_point(glass, Vec3(70, 60, -100)), p2));
  EXPECT_GT((p1 - p2).norm(), 0.05);
}

TEST(Projection, LookAtPutsTheTargetAtTheCentre) {
  Device d;
  d.intrinsics = {800, 600, 1200, 1200, 399.5, 299.5};
  d.pose = Pose::look_at(Vec3(100, 50, 500), Vec3(0, 0, -40), Vec3::UnitY());
  Vec2 p;
  ASSERT_TRUE(d.project(Vec3(0, 0, -40), p));
  EXPECT_NEAR(p.x(), 399.5, 1e-9);
  EXPECT_NEAR(p.y(), 299.5, 1e-9);
  // Up in the block is up in the image (smaller y); +x is to the right.
  ASSERT_TRUE(d.project(Vec3(0, 10, -40), p));
  EXPECT_LT(p.y(), 299.5);
  ASSERT_TRUE(d.project(Vec3(10, 0, -40), p));
  EXPECT_GT(p.x(), 399.5);
  EXPECT_NEAR(d.pose.rotation.determinant(), 1.0, 1e-12);
  // The ray through a pixel hits the point that projects there.
  const Vec3 dir = d.ray_direction(Vec2(123, 456));
  Vec2 back;
  ASSERT_TRUE(d.project(d.pose.centre() + 300 * dir, back));
  EXPECT_LT((back - Vec2(123, 456)).norm(), 1e-9);
}

}  // namespace
}  // namespace likeness::calib
