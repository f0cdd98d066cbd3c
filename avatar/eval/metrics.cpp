#include "avatar/eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "avatar/capture/clip_track.h"
#include "avatar/capture/face_measures.h"

namespace likeness::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Pearson r of x[i + shift] against y[i] over the valid overlap.
double shifted_r(std::span<const double> x, std::span<const double> y, int shift) {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  const long size_x = long(x.size()), size_y = long(y.size());
  for (long i = 0; i < size_y; ++i) {
    const long j = i + shift;
    if (j < 0 || j >= size_x) continue;
    const double a = x[size_t(j)], b = y[size_t(i)];
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    n += 1;
    sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b;
  }
  if (n < 3) return kNaN;
  const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  // A constant series (up to rounding) has no correlation: relative, so the scale of the
  // signal does not matter.
  const double eps = 1e-12;
  if (!(vx > eps * (sxx + 1e-300)) || !(vy > eps * (syy + 1e-300))) return kNaN;
  return cxy / std::sqrt(vx * vy);
}

}  // namespace

double mouth_squared_error(const Eigen::Matrix2Xd& predicted, const Eigen::Matrix2Xd& real) {
  return (predicted.middleCols(kMouthFirst, kMouthPoints) - real.middleCols(kMouthFirst, kMouthPoints))
      .colwise()
      .squaredNorm()
      .sum();
}

double inner_lip_aperture(const Eigen::Matrix2Xd& shape) {
  float xy[2 * capture::kPointCount];
  for (int i = 0; i < capture::kPointCount; ++i) {
    xy[2 * i] = static_cast<float>(shape(0, i));
    xy[2 * i + 1] = static_cast<float>(shape(1, i));
  }
  return capture::inner_lip_opening(xy);
}

double pearson_r(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) return kNaN;
  return shifted_r(x, y, 0);
}

std::optional<double> best_lag_frames(std::span<const double> predicted, std::span<const double> real,
                                      int max_lag) {
  std::vector<double> r;
  for (int lag = -max_lag; lag <= max_lag; ++lag) r.push_back(shifted_r(predicted, real, lag));
  int best = -1;
  for (int i = 0; i < int(r.size()); ++i)
    if (std::isfinite(r[size_t(i)]) && (best < 0 || r[size_t(i)] > r[size_t(best)])) best = i;
  if (best < 0) return std::nullopt;
  double lag = best - max_lag;
  if (best > 0 && best + 1 < int(r.size()) && std::isfinite(r[size_t(best - 1)]) &&
      std::isfinite(r[size_t(best + 1)])) {
    const double a = r[size_t(best - 1)], b = r[size_t(best)], c = r[size_t(best + 1)];
    const double curvature = a - 2 * b + c;
    // b is the maximum, so curvature <= 0; the vertex lies within half a frame of it.
    if (curvature < 0) lag += std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
  }
  return lag;
}

std::optional<bool> closure_reached(std::span<const double> predicted, std::span<const double> real, double fps,
                                    Segment segment, double widen, double tolerance) {
  const double from = (segment.start - widen) * fps, to = (segment.end + widen) * fps;
  const long first = std::max(0L, long(std::ceil(from)));
  const long last = std::min(long(std::min(predicted.size(), real.size())) - 1, long(std::floor(to)));
  double min_predicted = std::numeric_limits<double>::infinity(), min_real = min_predicted;
  bool any = false;
  for (long f = first; f <= last; ++f) {
    const double p = predicted[size_t(f)], q = real[size_t(f)];
    if (!std::isfinite(p) || !std::isfinite(q)) continue;
    any = true;
    min_predicted = std::min(min_predicted, p);
    min_real = std::min(min_real, q);
  }
  if (!any) return std::nullopt;
  return min_predicted <= min_real + tolerance;
}

}  // namespace likeness::eval
