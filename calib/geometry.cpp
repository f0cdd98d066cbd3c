#include "calib/geometry.h"

namespace likeness::calib {

Pose Pose::look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 z = (target - eye).normalized();
  const Vec3 x = (-up).cross(z).normalized();  // right-handed: x = y cross z with y about -up
  const Vec3 y = z.cross(x);
  Pose pose;
  pose.rotation.row(0) = x.transpose();
  pose.rotation.row(1) = y.transpose();
  pose.rotation.row(2) = z.transpose();
  pose.translation = -pose.rotation * eye;
  return pose;
}

bool Device::project(const Vec3& x_block, Vec2& pixel) const {
  const Vec3 d = pose.to_device(x_block);
  if (d.z() <= 1e-9) return false;
  pixel = {intrinsics.fx * d.x() / d.z() + intrinsics.cx, intrinsics.fy * d.y() / d.z() + intrinsics.cy};
  return true;
}

Vec3 Device::ray_direction(const Vec2& pixel) const {
  const Vec3 d((pixel.x() - intrinsics.cx) / intrinsics.fx, (pixel.y() - intrinsics.cy) / intrinsics.fy, 1.0);
  return (pose.rotation.transpose() * d).normalized();
}

}  // namespace likeness::calib
