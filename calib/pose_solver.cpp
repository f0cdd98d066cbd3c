#include "calib/pose_solver.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

using VecX = Eigen::VectorXd;

Mat3 rotation_from_vector(const Vec3& r) {
  const double angle = r.norm();
  if (angle < 1e-15) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Vec3 vector_from_rotation(const Mat3& m) {
  const Eigen::AngleAxisd aa(m);
  return aa.axis() * aa.angle();
}

// The unknowns: rotation vector, translation, then optional focal length and centre.
struct Layout {
  bool focal = false, centre = false;
  int size() const { return 6 + (focal ? 1 : 0) + (centre ? 2 : 0); }
};

Device device_from(const VecX& p, const Layout& layout, const Intrinsics& base) {
  Device d;
  d.intrinsics = base;
  d.pose.rotation = rotation_from_vector(p.segment<3>(0));
  d.pose.translation = p.segment<3>(3);
  int k = 6;
  if (layout.focal) {
    const double aspect = base.fy / base.fx;
    d.intrinsics.fx = p[k];
    d.intrinsics.fy = p[k] * aspect;
    ++k;
  }
  if (layout.centre) { d.intrinsics.cx = p[k]; d.intrinsics.cy = p[k + 1]; }
  return d;
}

VecX params_from(const Device& d, const Layout& layout) {
  VecX p(layout.size());
  p.segment<3>(0) = vector_from_rotation(d.pose.rotation);
  p.segment<3>(3) = d.pose.translation;
  int k = 6;
  if (layout.focal) p[k++] = d.intrinsics.fx;
  if (layout.centre) { p[k] = d.intrinsics.cx; p[k + 1] = d.intrinsics.cy; }
  return p;
}

// Residual vector (2 per point) of the model; a point the model cannot project counts 1e3 px.
VecX residuals(const VecX& p, const Layout& layout, const Intrinsics& base, const GlassFront& glass, GlassModel model,
               const std::vector<Vec3>& obj, const std::vector<Vec2>& img) {
  const Device d = device_from(p, layout, base);
  VecX r(2 * obj.size());
  for (size_t i = 0; i < obj.size(); ++i) {
    Vec2 px;
    // Apparent points are precomputed by the caller, so the model here is a plain pinhole.
    const bool ok = model == GlassModel::Exact ? project_through_glass(d, glass, obj[i], px) : d.project(obj[i], px);
    const Vec2 e = ok ? Vec2(px - img[i]) : Vec2(1e3, 1e3);
    r[2 * i] = e.x();
    r[2 * i + 1] = e.y();
  }
  return r;
}

// Levenberg-Marquardt with a central-difference Jacobian. Returns iterations used.
int levenberg_marquardt(VecX& p, const Layout& layout, const Intrinsics& base, const GlassFront& glass,
                        GlassModel model, const std::vector<Vec3>& obj, const std::vector<Vec2>& img) {
  double lambda = 1e-3;
  VecX r = residuals(p, layout, base, glass, model, obj, img);
  double cost = r.squaredNorm();
  int it = 0;
  for (; it < 100; ++it) {
    Eigen::MatrixXd J(r.size(), p.size());
    for (int k = 0; k < p.size(); ++k) {
      const double step = k < 3 ? 1e-7 : 1e-6 * std::max(1.0, std::abs(p[k]));
      VecX a = p, b = p;
      a[k] += step;
      b[k] -= step;
      J.col(k) = (residuals(a, layout, base, glass, model, obj, img) - residuals(b, layout, base, glass, model, obj, img)) /
                 (2 * step);
    }
    const Eigen::MatrixXd H = J.transpose() * J;
    const VecX g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd A = H;
      A.diagonal() += lambda * H.diagonal().cwiseMax(1e-12);
      const VecX delta = A.ldlt().solve(-g);
      const VecX q = p + delta;
      const VecX rq = residuals(q, layout, base, glass, model, obj, img);
      const double cq = rq.squaredNorm();
      if (cq < cost) {
        const double drop = cost - cq;
        p = q;
        r = rq;
        cost = cq;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (drop < 1e-14 * (1 + cost) || delta.norm() < 1e-13 * (1 + p.norm())) return it + 1;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return it;
}

std::vector<size_t> sample_indices(size_t n, size_t k, uint64_t seed) {
  std::vector<size_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  if (k >= n) return idx;
  std::mt19937_64 rng(seed);
  for (size_t i = 0; i < k; ++i) std::swap(idx[i], idx[i + rng() % (n - i)]);
  idx.resize(k);
  std::sort(idx.begin(), idx.end());
  return idx;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

void check_point_geometry(const std::vector<Vec3>& points, bool free_intrinsics) {
  if (points.size() < 6)
    throw Error("too few points: " + std::to_string(points.size()) + " correspondences, at least 6 are needed");
  Vec3 mean = Vec3::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  Mat3 cov = Mat3::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov / double(points.size()));
  const Vec3 s = eig.eigenvalues().cwiseMax(0).cwiseSqrt();  // spreads in mm, ascending
  if (s[2] < 1e-6) throw Error("degenerate points: all surface points coincide");
  if (s[1] < 1e-3 * s[2]) throw Error("degenerate points: the surface points are collinear");
  if (free_intrinsics && s[0] < 1e-3 * s[2])
    throw Error("degenerate points: the surface points are coplanar, which cannot fix focal length or centre; "
                "use known intrinsics or points at different depths");
}

std::vector<double> reprojection_errors(const std::vector<Correspondence>& points, const Device& projector,
                                        const GlassFront& glass, GlassModel model) {
  std::vector<double> e(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    Vec2 px;
    e[i] = project_with_model(projector, glass, model, points[i].surface, px) ? (px - points[i].projector).norm() : 1e3;
  }
  return e;
}

SolveResult solve_projector(const std::vector<Correspondence>& points, const Intrinsics& intrinsics,
                            const GlassFront& glass, const SolveOptions& o) {
  std::vector<Vec3> surface;
  surface.reserve(points.size());
  for (const auto& c : points) surface.push_back(c.surface);
  check_point_geometry(surface, o.free_focal || o.free_centre);
  if (intrinsics.fx <= 0 || intrinsics.fy <= 0 || intrinsics.width <= 0 || intrinsics.height <= 0)
    throw Error("projector intrinsics are missing (focal length and resolution must be positive)");

  // The straight-pinhole points RANSAC and the apparent-model LM see.
  auto straight = [&](const Vec3& x) { return o.model == GlassModel::Ignore ? x : apparent_point(glass, x); };
  Device start;
  start.intrinsics = intrinsics;
  if (o.initial_pose != nullptr) {
    start.pose = *o.initial_pose;
  } else {
    const auto idx = sample_indices(points.size(), size_t(o.ransac_sample), o.seed);
    std::vector<cv::Point3d> obj;
    std::vector<cv::Point2d> img;
    for (size_t i : idx) {
      const Vec3 x = straight(points[i].surface);
      obj.emplace_back(x.x(), x.y(), x.z());
      img.emplace_back(points[i].projector.x(), points[i].projector.y());
    }
    const cv::Matx33d K(intrinsics.fx, 0, intrinsics.cx, 0, intrinsics.fy, intrinsics.cy, 0, 0, 1);
    // The same Brown-Conrady coefficients in the same order (calib/geometry.h): OpenCV undistorts
    // the projector pixels before EPnP, so the start agrees with the LM's model below.
    const cv::Matx<double, 5, 1> dist(intrinsics.distortion[0], intrinsics.distortion[1], intrinsics.distortion[2],
                                      intrinsics.distortion[3], intrinsics.distortion[4]);
    cv::Mat rvec, tvec;
    std::vector<int> inl;
    const bool ok = cv::solvePnPRansac(obj, img, K, dist, rvec, tvec, false, 500,
                                       float(o.ransac_threshold_px), 0.999, inl, cv::SOLVEPNP_EPNP);
    if (!ok || inl.size() < 6)
      throw Error("pose solve: RANSAC found no projector pose that fits the correspondences (" +
                  std::to_string(inl.size()) + " inliers of " + std::to_string(obj.size()) + ")");
    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) start.pose.rotation(i, j) = R(i, j);
      start.pose.translation[i] = tvec.at<double>(i);
    }
  }

  Layout layout{o.free_focal, o.free_centre};
  VecX p = params_from(start, layout);
  const GlassModel lm_model = o.model == GlassModel::Exact ? GlassModel::Exact : GlassModel::Ignore;
  SolveResult result;
  double threshold = o.ransac_threshold_px;
  // Two rounds: fit the inliers of the start, then re-pick inliers under the refined model.
  for (int round = 0; round < 2; ++round) {
    const Device current = device_from(p, layout, intrinsics);
    const auto err = reprojection_errors(points, current, glass, o.model);
    std::vector<size_t> candidates;
    for (size_t i = 0; i < points.size(); ++i)
      if (err[i] <= threshold) candidates.push_back(i);
    if (candidates.size() < 6)
      throw Error("pose solve: only " + std::to_string(candidates.size()) + " correspondences fit the projector model");
    const int limit = o.model == GlassModel::Exact ? o.refine_sample / 3 : o.refine_sample;
    const auto pick = sample_indices(candidates.size(), size_t(limit), o.seed + 1 + uint64_t(round));
    std::vector<Vec3> obj;
    std::vector<Vec2> img;
    for (size_t k : pick) {
      const auto& c = points[candidates[k]];
      obj.push_back(o.model == GlassModel::Exact ? c.surface : straight(c.surface));
      img.push_back(c.projector);
    }
    result.iterations += levenberg_marquardt(p, layout, intrinsics, glass, lm_model, obj, img);
  }
  result.projector = device_from(p, layout, intrinsics);
  result.residual_px = reprojection_errors(points, result.projector, glass, o.model);
  double sum = 0;
  std::vector<double> inl;
  result.inlier.assign(points.size(), 0);
  for (size_t i = 0; i < points.size(); ++i) {
    if (result.residual_px[i] > threshold) continue;
    result.inlier[i] = 1;
    ++result.inliers;
    sum += result.residual_px[i] * result.residual_px[i];
    inl.push_back(result.residual_px[i]);
  }
  result.rms_px = result.inliers > 0 ? std::sqrt(sum / result.inliers) : 0;
  result.median_px = median_of(inl);
  return result;
}

}  // namespace likeness::calib
