#include "kiosk/ui/capture_solve.h"

#include <system_error>

#include "avatar/common/error.h"
#include "calib/correspondences.h"
#include "calib/pictures.h"
#include "calib/warp_map.h"

namespace likeness::ui {

CaptureSolve solve_capture(const std::vector<cv::Mat>& frames, const calib::GrayCode& code,
                           const calib::SurfaceView& camera_view, const calib::Intrinsics& intrinsics,
                           const calib::GlassFront& glass, const calib::SolveOptions& options) {
  if (frames.empty()) throw Error("the capture holds no frames");
  if (frames[0].cols != camera_view.width || frames[0].rows != camera_view.height)
    throw Error("the camera delivers " + std::to_string(frames[0].cols) + "x" + std::to_string(frames[0].rows) +
                " frames but its model is for " + std::to_string(camera_view.width) + "x" +
                std::to_string(camera_view.height));
  CaptureSolve r;
  r.decode = calib::decode_gray_code(frames, code);
  r.correspondences = calib::make_correspondences(r.decode, camera_view, 2);
  r.solve = calib::solve_projector(r.correspondences, intrinsics, glass, options);
  r.decode_valid_share = r.decode.lit_pixels > 0 ? double(r.decode.valid_pixels) / r.decode.lit_pixels : 0;
  r.uncertain_lsb_share =
      r.decode.valid_pixels > 0 ? double(r.decode.uncertain_lsb_pixels) / r.decode.valid_pixels : 0;
  calib::QualityInputs qi;
  qi.decode_valid_share = r.decode_valid_share;
  qi.reproj_rms_px = r.solve.rms_px;
  qi.inlier_share = r.correspondences.empty() ? 0 : double(r.solve.inliers) / double(r.correspondences.size());
  qi.correspondences = int(r.correspondences.size());
  qi.decode_scatter_px = r.decode.fit_residual_px;
  qi.uncertain_lsb_share = r.uncertain_lsb_share;
  r.quality = calib::grade_quality(qi);
  return r;
}

calib::Calibration capture_calibration(const CaptureSolve& r, const calib::Surface& surface,
                                       const calib::GlassFront& glass, calib::GlassModel model,
                                       const std::string& projector_name) {
  calib::Calibration c;
  c.projector_name = projector_name;
  c.projector = r.solve.projector;
  c.glass = glass;
  c.model = model;
  c.surface_hash = surface.hash;
  c.surface_source = surface.source;
  c.block_size = surface.block_size;
  // Every 4th of the solve's points (every 8th camera pixel) is enough to redo the solve and
  // keeps the file small, as `calib simulate --out` does.
  for (size_t i = 0; i < r.correspondences.size(); i += 4) c.correspondences.push_back(r.correspondences[i]);
  c.stats = {"automatic",
             r.solve.rms_px,
             int(r.correspondences.size()),
             r.solve.inliers,
             r.decode_valid_share,
             r.quality.grade,
             r.quality.reasons};
  return c;
}

void write_capture_outputs(const CaptureSolve& r, const calib::Calibration& c, const calib::Surface& surface,
                           const cv::Mat& white_frame, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot create '" + dir.string() + "': " + ec.message());
  calib::save_picture(calib::residual_map(r.correspondences, r.solve, c.output_width(), c.output_height()),
                      dir / "residuals.png");
  calib::save_picture(calib::coverage_map(white_frame, r.decode), dir / "coverage.png");
  calib::save_warp_map(calib::bake_warp_map(c, surface), dir / "warp.warp");
  calib::save_calibration(c, dir / "calibration.json");
}

}  // namespace likeness::ui
