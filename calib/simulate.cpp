#include "calib/simulate.h"

#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "calib/correspondences.h"

namespace likeness::calib {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

double misregistration_px(const SimCapture& capture, const Device& truth, const Device& estimate,
                          const GlassFront& glass, GlassModel model) {
  const auto& view = capture.camera_view;
  double sum = 0;
  size_t n = 0;
  for (int y = 0; y < view.height; y += 3)
    for (int x = 0; x < view.width; x += 3) {
      if (!capture.lit.at<uint8_t>(y, x)) continue;
      const Vec3& X = view.point[view.index(x, y)];
      Vec2 a, b;
      if (!project_through_glass(truth, glass, X, a) || !project_with_model(estimate, glass, model, X, b)) continue;
      sum += (a - b).squaredNorm();
      ++n;
    }
  return n > 0 ? std::sqrt(sum / double(n)) : 0.0;
}

SimRun run_simulation(const SimSettings& settings, const Surface& surface, const SolveOptions& solve,
                      const Intrinsics* intrinsics_guess, const DecodeOptions& decode_options,
                      const GeometryRenderer& geometry) {
  SimRun run;
  SimReport& r = run.report;
  r.truth = make_sim_rig(settings, surface);
  const GrayCode code(settings.projector_width, settings.projector_height);

  auto t0 = std::chrono::steady_clock::now();
  run.capture = simulate_capture(settings, r.truth, surface, code, geometry);
  r.seconds_render = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  run.decode = decode_gray_code(run.capture.frames, code, decode_options);
  r.seconds_decode = seconds_since(t0);

  // Decode figures against the truth.
  double sum = 0, sum_int = 0;
  size_t valid = 0, gross = 0, good = 0;
  for (int y = 0; y < run.capture.lit.rows; ++y)
    for (int x = 0; x < run.capture.lit.cols; ++x) {
      if (!run.capture.lit.at<uint8_t>(y, x)) continue;
      ++r.lit_pixels;
      if (!run.decode.valid.at<uint8_t>(y, x)) continue;
      ++valid;
      const auto t = run.capture.true_projector.at<cv::Vec2f>(y, x);
      const auto d = run.decode.projector.at<cv::Vec2f>(y, x);
      const auto k = run.decode.integer.at<cv::Vec2i>(y, x);
      const double e2 = double(d[0] - t[0]) * (d[0] - t[0]) + double(d[1] - t[1]) * (d[1] - t[1]);
      if (e2 > 4.0) { ++gross; continue; }
      ++good;
      sum += e2;
      const double ex = double(k[0]) - t[0], ey = double(k[1]) - t[1];
      sum_int += ex * ex + ey * ey;
    }
  r.decode_valid = r.lit_pixels > 0 ? double(valid) / r.lit_pixels : 0;
  r.gross_errors = valid > 0 ? double(gross) / double(valid) : 0;
  r.corr_rms_px = good > 0 ? std::sqrt(sum / double(good)) : 0;
  r.integer_rms_px = good > 0 ? std::sqrt(sum_int / double(good)) : 0;
  r.decode_scatter_px = run.decode.fit_residual_px;
  r.uncertain_lsb_share = valid > 0 ? double(run.decode.uncertain_lsb_pixels) / double(valid) : 0;

  t0 = std::chrono::steady_clock::now();
  const auto corr = make_correspondences(run.decode, run.capture.camera_view, 2);
  r.correspondences = int(corr.size());
  const Intrinsics intr = intrinsics_guess != nullptr ? *intrinsics_guess : r.truth.projector.intrinsics;
  r.solve = solve_projector(corr, intr, r.truth.glass, solve);
  r.seconds_solve = seconds_since(t0);
  r.inliers = r.solve.inliers;
  r.reproj_rms_px = r.solve.rms_px;
  r.misreg_px = misregistration_px(run.capture, r.truth.projector, r.solve.projector, r.truth.glass, solve.model);
  r.focal_error = r.solve.projector.intrinsics.fx / r.truth.projector.intrinsics.fx - 1.0;
  const Mat3 dR = r.solve.projector.pose.rotation * r.truth.projector.pose.rotation.transpose();
  r.rotation_error_deg = Eigen::AngleAxisd(dR).angle() * 180.0 / 3.14159265358979323846;
  r.translation_error_mm = (r.solve.projector.pose.centre() - r.truth.projector.pose.centre()).norm();

  QualityInputs qi;
  qi.decode_valid_share = run.decode.lit_pixels > 0 ? double(run.decode.valid_pixels) / run.decode.lit_pixels : 0;
  qi.reproj_rms_px = r.reproj_rms_px;
  qi.inlier_share = corr.empty() ? 0 : double(r.inliers) / double(corr.size());
  qi.correspondences = r.correspondences;
  qi.decode_scatter_px = run.decode.fit_residual_px;
  qi.uncertain_lsb_share = r.uncertain_lsb_share;
  r.quality = grade_quality(qi);
  return run;
}

nlohmann::json to_json(const SimReport& r) {
  nlohmann::json j;
  j["decode_valid"] = r.decode_valid;
  j["gross_errors"] = r.gross_errors;
  j["corr_rms_px"] = r.corr_rms_px;
  j["reproj_rms_px"] = r.reproj_rms_px;
  j["misreg_px"] = r.misreg_px;
  j["quality"] = r.quality.grade;
  j["quality_reasons"] = r.quality.reasons;
  j["integer_rms_px"] = r.integer_rms_px;
  j["decode_scatter_px"] = r.decode_scatter_px;
  j["uncertain_lsb_share"] = r.uncertain_lsb_share;
  j["lit_pixels"] = r.lit_pixels;
  j["correspondences"] = r.correspondences;
  j["inliers"] = r.inliers;
  j["rotation_error_deg"] = r.rotation_error_deg;
  j["translation_error_mm"] = r.translation_error_mm;
  j["focal_error"] = r.focal_error;
  j["seconds"] = {{"render", r.seconds_render}, {"decode", r.seconds_decode}, {"solve", r.seconds_solve}};
  return j;
}

}  // namespace likeness::calib
