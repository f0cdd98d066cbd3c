#pragma once
// Correspondences projector pixel <-> surface point, made from a decoded capture: a valid
// camera pixel gives the projector pixel (decoded) that lit the surface point the camera sees
// there (the camera's own model and pose relative to the block give that point; in the
// simulation they are the simulated camera's).
#include <cstdint>
#include <vector>

#include "calib/decoder.h"
#include "calib/surface_view.h"

namespace likeness::calib {

struct Correspondence {
  Vec2 camera;     // camera pixel
  Vec2 projector;  // projector pixel
  Vec3 surface;    // block frame, mm
};

// Every `stride`-th valid camera pixel in x and y where the camera also sees the surface.
std::vector<Correspondence> make_correspondences(const DecodeResult& decode, const SurfaceView& camera_view,
                                                 int stride = 2);

}  // namespace likeness::calib
