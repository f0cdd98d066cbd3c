#pragma once
// A simulated rig: a virtual projector and a virtual camera in known poses look at the engraved
// surface inside the glass block. Each projector frame is rendered as the camera would capture
// it (projector gamma and black level, ambient light, shading, projector shadows, lens blur,
// sensor noise, 8-bit), so tests can run the real decoder and solver against known truth. What
// each camera pixel sees comes from simulate_geometry (the CPU reference: the mesh rasterised
// with exactly refracted vertices, every pixel's point projected exactly) or from the engine
// (calib/sim_rig_engine.h, what the commands use by default).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/gray_code.h"
#include "calib/refraction.h"
#include "calib/surface_view.h"

namespace likeness::calib {

struct SimSettings {
  int projector_width = 640, projector_height = 400;
  int camera_width = 800, camera_height = 600;
  double noise_levels = 2.0;       // sensor noise, standard deviation in 8-bit levels
  double blur_px = 0.7;            // camera lens blur, Gaussian sigma in camera pixels
  double gamma = 2.2;              // projector response
  double projector_black = 0.02;   // projector black level, share of white
  double ambient_levels = 12.0;    // ambient light seen by the camera, 8-bit levels
  double white_levels = 200.0;     // a fully lit, head-on surface point, 8-bit levels
  double incidence_deg = 10.0;     // projector axis to the front-face normal
  double camera_incidence_deg = 25.0;
  double projector_distance_mm = 1000.0;  // a long throw: the paraxial model's error grows with the ray fan
  double camera_distance_mm = 600.0;
  double glass_index = 1.52;
  // The projector lens's distortion (k1 k2 p1 p2 k3, calib/geometry.h); zero: a pinhole.
  std::array<double, 5> projector_distortion{};
  uint64_t seed = 1;

  // nominal (noise 2, blur 0.7), harsh (5, 1.5), very-harsh (8, 2.5), noise-free (0, 0).
  // Throws likeness::Error naming the preset when it is unknown.
  static SimSettings preset(const std::string& name);
};

// "k1,k2,p1,p2" or "k1,k2,p1,p2,k3" (e.g. "-0.15,0.05,0,0"), or "barrel" for the tests' lens
// (k1 -0.45, k2 0.15: 7.3 px at the simulated projector's border). Throws likeness::Error naming
// the text when it is neither.
std::array<double, 5> parse_distortion(const std::string& text);

// The true rig: devices in the block frame, the glass front face.
struct SimRig {
  Device projector;
  Device camera;
  GlassFront glass;
};

// Throws likeness::Error when settings.projector_distortion folds over the image.
SimRig make_sim_rig(const SimSettings& settings, const Surface& surface);

struct SimCapture {
  std::vector<cv::Mat> frames;  // camera images (CV_8U), in GrayCode frame order
  cv::Mat true_projector;       // CV_32FC2: the projector pixel lighting each camera pixel, NaN if unlit
  cv::Mat lit;                  // CV_8U: 255 where the camera sees a surface point the projector lights
  cv::Mat shade;                // CV_32F: how much of the projector's light a lit pixel returns
  SurfaceView camera_view;      // the surface as the camera sees it (exact refraction)
};

// The capture's geometry without frames: what each camera pixel sees, which projector pixel
// lights it and how much light it returns (callers may scale `shade`, e.g. by a target's albedo,
// before rendering frames with render_camera_frame).
SimCapture simulate_geometry(const SimRig& rig, const Surface& surface);

// Who computes a capture's geometry (true_projector, lit, shade, camera_view; no frames):
// simulate_geometry, the CPU reference, or the engine's camera view (calib/sim_rig_engine.h,
// what the commands use by default). An empty one means simulate_geometry.
using GeometryRenderer = std::function<SimCapture(const SimRig&, const Surface&)>;

// Renders the whole Gray-code sequence from `geometry`'s view (frames always on the CPU by
// render_camera_frame); deterministic for a given settings.seed.
SimCapture simulate_capture(const SimSettings& settings, const SimRig& rig, const Surface& surface,
                            const GrayCode& code, const GeometryRenderer& geometry = {});

// The camera image of one projector frame (8-bit, any content), for verify and custom patterns.
cv::Mat render_camera_frame(const SimSettings& settings, const SimCapture& geometry, const cv::Mat& projector_frame,
                            cv::RNG& rng);

}  // namespace likeness::calib
