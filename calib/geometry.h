#pragma once
// Rig geometry in the glass block's frame (millimetres): pinhole devices (projector, camera) and
// the block's front face. Block frame: origin at the centre of the front face, +z out of the
// glass towards the devices, so the engraved surface lies at z < 0.
//
// Pixel convention (OpenCV's): pixel (i, j) covers [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5], so
// integer coordinates are pixel centres.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace likeness::calib {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // distortion is fixed at zero (see docs/calibration.md)

  bool contains(const Vec2& px) const {
    return px.x() >= -0.5 && px.y() >= -0.5 && px.x() < width - 0.5 && px.y() < height - 0.5;
  }
};

// x_device = rotation * x_block + translation; the device looks along its +z.
struct Pose {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();

  Vec3 centre() const { return -rotation.transpose() * translation; }
  Vec3 to_device(const Vec3& x) const { return rotation * x + translation; }
  // The pose of a device at `eye` looking at `target`, image y pointing along -up.
  static Pose look_at(const Vec3& eye, const Vec3& target, const Vec3& up);
};

struct Device {
  Intrinsics intrinsics;
  Pose pose;

  // Straight pinhole projection of a block-frame point; false when behind the device.
  bool project(const Vec3& x_block, Vec2& pixel) const;
  // The unit ray direction (block frame) through a pixel; it starts at pose.centre().
  Vec3 ray_direction(const Vec2& pixel) const;
};

// The block's front face and refractive index. The engraving is behind the plane (inside).
struct GlassFront {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit, pointing out of the glass
  double index = 1.52;          // crown glass

  // Depth of x below the front face (positive inside the glass).
  double depth(const Vec3& x) const { return -normal.dot(x - point); }
};

}  // namespace likeness::calib
