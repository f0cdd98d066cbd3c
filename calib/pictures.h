#pragma once
// Pictures for the installer (PNG, written atomically): the solve's residual map in projector
// pixels, the decode's coverage in the camera image, and the surface's wireframe over the camera
// image under a projector model (before/after overlays).
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/decoder.h"
#include "calib/pose_solver.h"
#include "calib/surface.h"

namespace likeness::calib {

// Residuals as colour (green 0 px .. yellow .. red >= full_scale_px) at each correspondence's
// projector pixel, on black; outliers in magenta.
cv::Mat residual_map(const std::vector<Correspondence>& points, const SolveResult& solve, int width, int height,
                     double full_scale_px = 1.0);

// The white frame in grey; valid decodes tinted green, lit but undecoded pixels red.
cv::Mat coverage_map(const cv::Mat& white_frame, const DecodeResult& decode);

// The surface's edges drawn where `device` (e.g. the camera) sees them, over `background`
// (grey or BGR). The projector's model is used as the camera here so the same function draws the
// projector's own view of the wireframe (the manual path's preview).
cv::Mat wireframe_overlay(const cv::Mat& background, const Surface& surface, const Device& device,
                          const GlassFront& glass, GlassModel model, const cv::Scalar& colour);

// BGR or grey 8-bit Mat to PNG via avatar/common (atomic).
void save_picture(const cv::Mat& image, const std::filesystem::path& path);

}  // namespace likeness::calib
