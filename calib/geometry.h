#pragma once
// Rig geometry in the glass block's frame (millimetres): devices (projector, camera) as pinholes
// with Brown-Conrady lens distortion, and the block's front face. Block frame: origin at the
// centre of the front face, +z out of the glass towards the devices, so the engraved surface lies
// at z < 0.
//
// Pixel convention (OpenCV's): pixel (i, j) covers [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5], so
// integer coordinates are pixel centres.
#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace likeness::calib {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// The lens: focal lengths and principal point (pixels) and the Brown-Conrady distortion in
// OpenCV's order and form (k1 k2 p1 p2 k3), so files, cv::calibrateCamera and cv::projectPoints
// agree on what the numbers mean. With x, y the ideal normalised coordinates (x/z, y/z) and
// r2 = x^2 + y^2:
//   x' = x (1 + k1 r2 + k2 r2^2 + k3 r2^3) + 2 p1 x y + p2 (r2 + 2 x^2)
//   y' = y (1 + k1 r2 + k2 r2^2 + k3 r2^3) + p1 (r2 + 2 y^2) + 2 p2 x y
// and the pixel is (fx x' + cx, fy y' + cy).
struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, 5> distortion{};  // k1 k2 p1 p2 k3; all zero: a plain pinhole

  bool contains(const Vec2& px) const {
    return px.x() >= -0.5 && px.y() >= -0.5 && px.x() < width - 0.5 && px.y() < height - 0.5;
  }
  bool distorted() const;

  // Ideal normalised coordinates -> distorted normalised coordinates (the formula above).
  Vec2 distort(const Vec2& ideal) const;
  // The 2x2 Jacobian of distort at `ideal`.
  Eigen::Matrix2d distort_jacobian(const Vec2& ideal) const;
  // The inverse of distort: Newton's method from the distorted point, at most
  // kUndistortIterations steps, to |distort(ideal) - distorted| < 1e-13 (see geometry.cpp for
  // why it converges over the image of a lens that check_distortion accepts).
  Vec2 undistort(const Vec2& distorted) const;

  // Pixel of an ideal normalised point, and the ideal normalised point of a pixel.
  Vec2 to_pixel(const Vec2& ideal) const { return pixel_of_distorted(distort(ideal)); }
  Vec2 to_normalised(const Vec2& pixel) const { return undistort(distorted_of_pixel(pixel)); }
  Vec2 pixel_of_distorted(const Vec2& d) const { return {fx * d.x() + cx, fy * d.y() + cy}; }
  Vec2 distorted_of_pixel(const Vec2& px) const { return {(px.x() - cx) / fx, (px.y() - cy) / fy}; }

  // Whether an ideal point lies where the lens model is one-to-one: its radial part
  // r (1 + k1 r2 + k2 r2^2 + k3 r2^3) must grow with r all the way out to it. Beyond the first
  // radius where it turns back, the polynomial folds distant rays back into the image (even where
  // it grows again further out); they are not seen.
  bool in_field(const Vec2& ideal) const;

  // Largest displacement (pixels) the distortion causes anywhere on the image's border.
  double max_border_displacement_px() const;
};

inline constexpr int kUndistortIterations = 30;

// Empty when the distortion is usable: finite, and its mapping one-to-one (no fold) over the
// whole image with a margin; otherwise the reason, for an error message. Every loader of a lens
// calls it (intrinsics and calibration files), so Device::ray_direction is only ever asked to
// invert a lens where its iteration converges.
std::string check_distortion(const Intrinsics& intrinsics);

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

  // Projection of a block-frame point through the lens (straight rays, then the distortion);
  // false when behind the device or outside the lens model's one-to-one field (in_field).
  bool project(const Vec3& x_block, Vec2& pixel) const;
  // The unit ray direction (block frame) through a pixel, the distortion undone; it starts at
  // pose.centre().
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
