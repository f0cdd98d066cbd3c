#pragma once
// The simulated camera's view of a lit surface, rasterised by the engine: which projector pixel
// lights each camera pixel, whether it is lit at all (projector shadows), how much light it
// returns, and the surface point seen there. The caller (calib/sim_rig_engine.h) projects every
// triangle corner into both devices on the CPU (exact refraction through the glass) and hands
// over plain floats; this pass knows nothing of glass, OpenCV or calibration.
//
// Two draws: (1) the mesh in the projector's pixels keeps the nearest distance per projector
// pixel (the shadow map); (2) the mesh in the camera's pixels, depth-tested by distance from the
// camera, interpolates the corners' projector pixels, shade and surface point, and marks a pixel
// lit when the projector's nearest surface at that projector pixel is this point (within a
// tolerance). Interpolation is linear in the target image (w = 1), the same rule as the CPU
// rasteriser in calib/surface_view.cpp.
#include <cstdint>
#include <span>
#include <vector>

namespace likeness::engine {

class Context;

// One triangle corner (three per triangle, not indexed: the shade and the triangle id belong to
// the triangle). Pixel coordinates use OpenCV's convention: integers are pixel centres.
struct CameraViewCorner {
  float camera_x = 0, camera_y = 0, camera_distance = 0;           // camera pixel; mm from the camera
  float projector_x = 0, projector_y = 0, projector_distance = 0;  // projector pixel; mm from the projector
  float shade = 0;         // share of the projector's light the surface returns to the camera here
  float projector_ok = 0;  // 1 when the projector sees this corner at all (0: pixels near it stay unlit)
  float x = 0, y = 0, z = 0;  // the corner's surface point (caller's frame and unit)
  float u = 0, v = 0;
  float triangle = 0;      // the caller's triangle index (exact in a float up to 2^24)
  // The corner's depth along the projector's axis (> 0). The projector pixel is interpolated as
  // the homogeneous (x w, y w, w) and divided per pixel: exact for a pinhole projector whatever
  // the triangle's tilt; only the glass's bending is left to the linear interpolation.
  float projector_w = 1;
};

struct CameraViewScene {
  uint32_t camera_width = 0, camera_height = 0;
  uint32_t projector_width = 0, projector_height = 0;
  std::span<const CameraViewCorner> camera_corners;     // triangles the camera sees all corners of
  std::span<const CameraViewCorner> projector_corners;  // triangles the projector sees all corners of
  float shadow_tolerance = 1.0f;  // a point farther than the projector's nearest by more is in shadow
};

// Per camera pixel, rows top-down, 4 floats each.
struct CameraViewImages {
  uint32_t width = 0, height = 0;
  std::vector<float> lighting;  // projector x, projector y, shade, lit (1 or 0; the rest 0 when unlit)
  std::vector<float> surface;   // point x, y, z, triangle (-1 where no surface is seen)
  std::vector<float> texture;   // u, v, 0, 0
};

// Renders both draws and reads the three images back (one submission, waited for).
// Throws std::invalid_argument for empty sizes, sizes the device cannot render, or a corner
// list whose length is not a multiple of 3.
CameraViewImages render_camera_view(Context& context, const CameraViewScene& scene);

}  // namespace likeness::engine
