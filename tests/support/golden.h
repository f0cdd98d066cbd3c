#pragma once
// Golden-image comparison. References live in tests/golden/<name>.png and are reviewed like code.
// On failure the actual image and an amplified difference are written to
// <build>/test-output/golden/. To accept new references after a deliberate change, run
// `tests/accept-golden` (it reruns the golden tests with LIKENESS_ACCEPT_GOLDEN=1).
#include <string>

#include "avatar/common/image_io.h"

namespace likeness::test {

struct Tolerance {
  int max_channel_difference = 8;     // per 8-bit channel
  double max_fraction_over = 0.002;   // share of pixels allowed to exceed it
};

struct GoldenResult {
  bool passed = false;
  std::string message;
  double fraction_over = 0.0;
  int largest_difference = 0;
};

GoldenResult compare_to_golden(const RgbaImage& actual, const std::string& name, const Tolerance& tolerance);

// Pixel statistics of two same-sized images (exposed for the comparator's own tests).
GoldenResult compare_images(const RgbaImage& expected, const RgbaImage& actual, const Tolerance& tolerance,
                            RgbaImage* diff_out = nullptr);

}  // namespace likeness::test
