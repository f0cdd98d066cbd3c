#pragma once
// The baked warp map: for every projector pixel, the avatar texture coordinate of the surface
// point its light lands on under the calibrated model, and whether it lands on the surface at
// all. The engine's warp pass samples the face-space image through it.
// File (.warp): a one-line text header, then raw 32-bit floats u, v, mask; written atomically.
#include <filesystem>
#include <vector>

#include "calib/calibration_file.h"
#include "calib/surface.h"

namespace likeness::calib {

struct WarpMap {
  int width = 0;
  int height = 0;
  std::vector<float> uvm;  // per pixel u, v, mask; rows top-down

  bool valid(int x, int y) const { return uvm[3 * (size_t(y) * width + x) + 2] > 0.5f; }
  size_t valid_count() const;
};

// Throws likeness::Error when the calibration is not for this surface.
WarpMap bake_warp_map(const Calibration& calibration, const Surface& surface);

void save_warp_map(const WarpMap& map, const std::filesystem::path& path);
WarpMap load_warp_map(const std::filesystem::path& path);

}  // namespace likeness::calib
