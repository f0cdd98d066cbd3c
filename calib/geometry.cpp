#include "calib/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

bool Intrinsics::distorted() const {
  return std::any_of(distortion.begin(), distortion.end(), [](double k) { return k != 0.0; });
}

Vec2 Intrinsics::distort(const Vec2& p) const {
  const auto& k = distortion;
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  return {x * radial + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x),
          y * radial + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y};
}

Eigen::Matrix2d Intrinsics::distort_jacobian(const Vec2& p) const {
  const auto& k = distortion;
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]));
  const double dradial_dr2 = k[0] + r2 * (2 * k[1] + 3 * r2 * k[4]);  // d radial / d r2; d r2 / dx = 2x
  Eigen::Matrix2d J;
  J(0, 0) = radial + 2 * x * x * dradial_dr2 + 2 * k[2] * y + 6 * k[3] * x;
  J(0, 1) = 2 * x * y * dradial_dr2 + 2 * k[2] * x + 2 * k[3] * y;
  J(1, 0) = 2 * x * y * dradial_dr2 + 2 * k[2] * x + 2 * k[3] * y;
  J(1, 1) = radial + 2 * y * y * dradial_dr2 + 6 * k[2] * y + 2 * k[3] * x;
  return J;
}

// Why Newton converges here: check_distortion accepts a lens only when distort is one-to-one
// with a positive Jacobian determinant over a disk of ideal points that maps onto the whole
// image and 20% beyond. On that disk distort is a smooth diffeomorphism, so the root is unique,
// the Jacobian is invertible along the way, and a Newton step that is halved until the residual
// falls (a backtracking line search on |distort(x) - d|) cannot stall; near the root the
// convergence is quadratic. The start is the distorted point itself (off by the lens's
// displacement there); the round trip is checked to 1e-6 px over whole images of strong lenses
// (tests/calib/lens_distortion_test.cpp). kUndistortIterations bounds the loop for any input,
// e.g. a pixel far outside the image, which may converge to a root beyond the fold (only points
// outside the image can get there, and Device::project never sees them: in_field).
Vec2 Intrinsics::undistort(const Vec2& d) const {
  if (!distorted()) return d;
  Vec2 x = d;
  Vec2 r = distort(x) - d;
  double cost = r.squaredNorm();
  for (int it = 0; it < kUndistortIterations && cost > 1e-26; ++it) {
    const Eigen::Matrix2d J = distort_jacobian(x);
    const double det = J.determinant();
    if (!(std::abs(det) > 1e-12)) break;
    const Vec2 step = J.inverse() * r;
    double scale = 1.0;
    bool improved = false;
    for (int half = 0; half < 30 && !improved; ++half, scale *= 0.5) {
      const Vec2 next = x - scale * step;
      const Vec2 rn = distort(next) - d;
      if (rn.squaredNorm() < cost) {
        x = next;
        r = rn;
        cost = rn.squaredNorm();
        improved = true;
      }
    }
    if (!improved) break;
  }
  return x;
}

bool Intrinsics::in_field(const Vec2& p) const {
  if (!distorted()) return true;
  const auto& k = distortion;
  // g(s) = d/dr of r (1 + k1 s + k2 s^2 + k3 s^3) with s = r^2; g(0) = 1. The point is in the field
  // when g stays positive on the whole of [0, s], not only at s: a barrel lens with k1 < 0 < k2
  // (9 k1^2 > 20 k2) turns back and then grows again, and rays beyond the fold would land in the
  // image. g is a cubic in s, so its minimum on [0, s] is at s or where g' = 0 (closed form).
  const auto g = [&](double s) { return 1 + s * (3 * k[0] + s * (5 * k[1] + s * 7 * k[4])); };
  const double s = p.squaredNorm();
  if (!(g(s) > 0)) return false;
  // g'(s) = 3 k1 + 10 k2 s + 21 k3 s^2
  const double a = 21 * k[4], b = 10 * k[1], c = 3 * k[0];
  const auto below_zero_at = [&](double critical) { return critical > 0 && critical < s && !(g(critical) > 0); };
  if (a == 0) return b == 0 || !below_zero_at(-c / b);
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return true;
  const double root = std::sqrt(disc);
  return !below_zero_at((-b - root) / (2 * a)) && !below_zero_at((-b + root) / (2 * a));
}

double Intrinsics::max_border_displacement_px() const {
  // The border's pixels taken as ideal points: how far the lens moves them (the same figure
  // either way round to first order, and it needs no inversion).
  double worst = 0;
  const int steps = 64;
  for (int side = 0; side < 4; ++side)
    for (int s = 0; s <= steps; ++s) {
      const double t = double(s) / steps;
      const double px = side < 2 ? t * (width - 1) : (side == 2 ? 0.0 : width - 1.0);
      const double py = side < 2 ? (side == 0 ? 0.0 : height - 1.0) : t * (height - 1);
      const Vec2 pixel(px, py);
      worst = std::max(worst, (to_pixel(distorted_of_pixel(pixel)) - pixel).norm());
    }
  return worst;
}

std::string check_distortion(const Intrinsics& in) {
  for (double k : in.distortion)
    if (!std::isfinite(k)) return "the lens distortion holds a value that is not a finite number";
  if (!in.distorted()) return "";
  char buf[256];
  // The largest distorted radius in the image (its corners), with a 20% margin.
  double reach = 0;
  for (const Vec2& corner : {Vec2(-0.5, -0.5), Vec2(in.width - 0.5, -0.5), Vec2(-0.5, in.height - 0.5),
                            Vec2(in.width - 0.5, in.height - 0.5)})
    reach = std::max(reach, in.distorted_of_pixel(corner).norm());
  reach *= 1.2;
  // Walk out along the radius until the radial map reaches `reach`; it must keep growing.
  const auto& k = in.distortion;
  const auto radial_out = [&](double r) { const double r2 = r * r; return r * (1 + r2 * (k[0] + r2 * (k[1] + r2 * k[4]))); };
  const int steps = 4000;
  const double dr = 4.0 * reach / steps;
  double radius = 0;
  for (int i = 1; i <= steps; ++i) {
    const double r = i * dr;
    if (!in.in_field(Vec2(r, 0))) {
      std::snprintf(buf, sizeof buf,
                    "the lens distortion folds: its radial mapping turns back at %.4f (normalised radius), inside the "
                    "image and its 20%% margin (%.4f); k1 k2 k3 = %.4g %.4g %.4g is not a lens",
                    r, reach, k[0], k[1], k[4]);
      return buf;
    }
    if (radial_out(r) >= reach) { radius = r; break; }
  }
  if (radius == 0) return "the lens distortion shrinks the image more than fourfold: it is not a lens";
  // Tangential terms too: the Jacobian's determinant stays positive on the whole disk.
  const int grid = 80;
  for (int iy = -grid; iy <= grid; ++iy)
    for (int ix = -grid; ix <= grid; ++ix) {
      const Vec2 p(radius * ix / grid, radius * iy / grid);
      if (p.norm() > radius) continue;
      if (!(in.distort_jacobian(p).determinant() > 0)) {
        std::snprintf(buf, sizeof buf,
                      "the lens distortion folds at normalised (%.4f, %.4f), inside the image and its 20%% margin: "
                      "k1 k2 p1 p2 k3 = %.4g %.4g %.4g %.4g %.4g is not a lens",
                      p.x(), p.y(), k[0], k[1], k[2], k[3], k[4]);
        return buf;
      }
    }
  return "";
}

bool Device::project(const Vec3& x_block, Vec2& pixel) const {
  const Vec3 d = pose.to_device(x_block);
  if (d.z() <= 1e-9) return false;
  const Vec2 ideal(d.x() / d.z(), d.y() / d.z());
  if (!intrinsics.in_field(ideal)) return false;
  pixel = intrinsics.to_pixel(ideal);
  return true;
}

Vec3 Device::ray_direction(const Vec2& pixel) const {
  const Vec2 ideal = intrinsics.to_normalised(pixel);
  return (pose.rotation.transpose() * Vec3(ideal.x(), ideal.y(), 1.0)).normalized();
}

}  // namespace likeness::calib
