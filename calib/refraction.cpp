#include "calib/refraction.h"

#include <cmath>

namespace likeness::calib {

Vec3 apparent_point(const GlassFront& glass, const Vec3& x) {
  const double d = glass.depth(x);
  if (d <= 0) return x;
  return x + glass.normal * (d * (1.0 - 1.0 / glass.index));
}

Vec3 entry_point(const GlassFront& glass, const Vec3& eye, const Vec3& x) {
  const double dx = glass.depth(x);      // below the face
  const double de = -glass.depth(eye);   // above the face
  if (dx <= 0 || de <= 0) return x;
  // Feet of eye and x on the plane; the path stays in the plane through them and the normal.
  const Vec3 eye_foot = eye - glass.normal * de;
  const Vec3 x_foot = x + glass.normal * dx;
  const Vec3 along = x_foot - eye_foot;
  const double length = along.norm();
  if (length < 1e-12) return eye_foot;
  const Vec3 unit = along / length;
  // Snell along the line: f(s) = s / |(s, de)| - n (L - s) / |(L - s, dx)| is increasing in s,
  // negative at 0 and positive at L. Newton from the paraxial guess, kept inside the bracket.
  const double n = glass.index;
  double lo = 0, hi = length;
  double s = length * de / (de + dx / n);
  for (int i = 0; i < 50; ++i) {
    const double a = std::sqrt(s * s + de * de);
    const double r = length - s;
    const double b = std::sqrt(r * r + dx * dx);
    const double f = s / a - n * r / b;
    if (f > 0) hi = s; else lo = s;
    const double df = de * de / (a * a * a) + n * dx * dx / (b * b * b);
    double next = s - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) < 1e-13 * (1.0 + length)) { s = next; break; }
    s = next;
  }
  return eye_foot + unit * s;
}

bool project_through_glass(const Device& device, const GlassFront& glass, const Vec3& x, Vec2& pixel) {
  return device.project(entry_point(glass, device.pose.centre(), x), pixel);
}

Vec3 refract_into(const GlassFront& glass, const Vec3& direction) {
  // Vector Snell: t = r d + (r c - sqrt(1 - r^2 (1 - c^2))) n with n facing the incoming ray.
  const Vec3 nrm = glass.normal;
  const double r = 1.0 / glass.index;
  const double c = -nrm.dot(direction);
  const double k = 1.0 - r * r * (1.0 - c * c);
  return (r * direction + (r * c - std::sqrt(k)) * nrm).normalized();
}

bool project_with_model(const Device& device, const GlassFront& glass, GlassModel model, const Vec3& x,
                        Vec2& pixel) {
  switch (model) {
    case GlassModel::Apparent: return device.project(apparent_point(glass, x), pixel);
    case GlassModel::Exact: return project_through_glass(device, glass, x, pixel);
    case GlassModel::Ignore: break;
  }
  return device.project(x, pixel);
}

}  // namespace likeness::calib
