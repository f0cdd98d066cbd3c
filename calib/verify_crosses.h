#pragma once
// `likeness calib verify`: the texture-space checker with a cross at each landmark's texture
// coordinate, projected through the calibration's warp; with a camera, where the crosses really
// land. The camera must be calibrated to the block (its model and pose, e.g. the simulated rig's
// camera or a --camera-model file): it says where each landmark vertex is in the camera image,
// and which surface point each camera pixel sees. A cross is found near its vertex's camera
// position in (crosses frame - dark frame); the surface point under its centre is where the light
// meant for the vertex landed. The error on the surface is that point's distance to the vertex
// (mm); in projector pixels it is the distance between that point's and the vertex's projector
// pixels under the calibration (the calibrated model's local scale stands in for the true one).
// What is measured is a smooth spot at each cross's centre, one landmark per frame: a cross a few
// projector pixels wide is sampled by the projector's coarse pixels into an aliased blob whose
// centroid sits up to half a pixel off (measured: 0.46 px mean on a true warp), while a Gaussian
// spot of 1.5 projector pixels sigma keeps its centre through that sampling; neighbouring
// landmarks, 10-15 camera pixels apart at the nose, would pull each other's centres if shown
// together. Each spot frame is divided by a white frame (both less a dark one), so what the
// surface returns (darker flanks, each engraved facet its own shade) does not pull the centroid.
// Landmarks whose surroundings the camera does not see whole (on its silhouette) are not measured.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "avatar/common/image_io.h"
#include "calib/calibration_file.h"
#include "calib/surface.h"
#include "calib/surface_view.h"

namespace likeness::calib {

// The verify pattern in texture space (size x size): the uv checker (or black) with a white
// cross centred exactly on each landmark's texture coordinate (anti-aliased, sub-pixel), so the
// crosses' centres are the landmarks' uvs; arms of `arm` x size texels.
RgbaImage verify_texture(const Surface& surface, const std::vector<uint32_t>& landmarks, uint32_t size, bool checker);

// The measured pattern for one landmark (size x size, black elsewhere): a spot round on the
// surface, each texel's level a Gaussian of its surface point's distance (mm) to the vertex, with
// a sigma of `sigma_px` projector pixels there (the calibration's local scale). Round in mm, not
// in uv: the texture's parametrisation stretches differently in every triangle, which moved a
// uv-round spot's centroid by 0.3 px (measured), while a surface-round one is symmetric about the
// vertex in any view to first order.
RgbaImage verify_spot_texture(const Surface& surface, uint32_t vertex, uint32_t size, const Calibration& calibration,
                              double sigma_px = 1.5);

// A camera that knows where it is relative to the block.
struct VerifyCamera {
  Device device;
  GlassFront glass;
  SurfaceView view;  // what each of its pixels sees (view_surface through the glass)
};

VerifyCamera make_verify_camera(const Surface& surface, const Device& camera, const GlassFront& glass);

struct VerifyOptions {
  int search_radius_px = 16;          // camera pixels around the vertex's expected position
  double min_contrast_levels = 20.0;  // white over dark in the whole search window, 8-bit levels
  double min_peak_share = 0.3;        // a spot whose brightest pixel gets less of the full light is not found
};

struct CrossResult {
  uint32_t vertex = 0;
  bool found = false;
  Vec2 camera_expected = Vec2::Zero();  // where the camera sees the vertex
  Vec2 camera_seen = Vec2::Zero();      // the cross's centre in the camera image
  double error_px = 0;                  // on the projector (calibration's model)
  double error_mm = 0;                  // on the surface
};

struct VerifyMeasurement {
  std::vector<CrossResult> crosses;
  int found = 0;
  double mean_px = 0, max_px = 0, mean_mm = 0, max_mm = 0;  // over the found crosses
};

// `crosses[i]`: the 8-bit grey camera frame of landmarks[i]'s spot alone (verify_spot_texture
// through the warp); `dark` and `white`: of a black and a white projector. Throws likeness::Error
// when the frames do not match the camera or the landmarks, or no cross is found.
VerifyMeasurement measure_verify_crosses(const std::vector<cv::Mat>& crosses, const cv::Mat& dark, const cv::Mat& white,
                                         const Surface& surface,
                                         const VerifyCamera& camera, const Calibration& calibration,
                                         const std::vector<uint32_t>& landmarks, const VerifyOptions& options = {});

}  // namespace likeness::calib
