#include "tests/support/golden.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace likeness::test {

GoldenResult compare_images(const RgbaImage& expected, const RgbaImage& actual, const Tolerance& tolerance,
                            RgbaImage* diff_out) {
  GoldenResult result;
  if (expected.width != actual.width || expected.height != actual.height) {
    result.message = "size differs: expected " + std::to_string(expected.width) + "x" +
                     std::to_string(expected.height) + ", got " + std::to_string(actual.width) + "x" +
                     std::to_string(actual.height);
    return result;
  }
  if (diff_out) {
    diff_out->width = actual.width;
    diff_out->height = actual.height;
    diff_out->pixels.assign(actual.pixels.size(), 255);
  }
  size_t over = 0;
  const size_t count = size_t(actual.width) * actual.height;
  for (size_t i = 0; i < count; ++i) {
    int largest = 0;
    for (int c = 0; c < 4; ++c)
      largest = std::max(largest, std::abs(int(expected.pixels[4 * i + c]) - int(actual.pixels[4 * i + c])));
    result.largest_difference = std::max(result.largest_difference, largest);
    if (largest > tolerance.max_channel_difference) ++over;
    if (diff_out) {
      // Amplified so that small differences are visible; red marks pixels over the tolerance.
      const auto a = static_cast<uint8_t>(std::min(255, largest * 8));
      uint8_t* d = &diff_out->pixels[4 * i];
      d[0] = largest > tolerance.max_channel_difference ? 255 : a;
      d[1] = d[2] = a;
    }
  }
  result.fraction_over = double(over) / double(count);
  result.passed = result.fraction_over <= tolerance.max_fraction_over;
  result.message = std::to_string(over) + " of " + std::to_string(count) + " pixels (" +
                   std::to_string(100.0 * result.fraction_over) + "%) differ by more than " +
                   std::to_string(tolerance.max_channel_difference) + "; allowed " +
                   std::to_string(100.0 * tolerance.max_fraction_over) + "%; largest difference " +
                   std::to_string(result.largest_difference);
  return result;
}

GoldenResult compare_to_golden(const RgbaImage& actual, const std::string& name, const Tolerance& tolerance) {
  namespace fs = std::filesystem;
  const fs::path reference = fs::path(LIKENESS_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
  const fs::path out_dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "golden";
  const char* accept = std::getenv("LIKENESS_ACCEPT_GOLDEN");
  if (accept && std::strcmp(accept, "1") == 0) {
    save_png(actual, reference);
    return {true, "accepted new reference " + reference.string(), 0.0, 0};
  }
  if (!fs::exists(reference)) {
    save_png(actual, out_dir / (name + ".actual.png"));
    return {false, "no reference " + reference.string() + "; review " + (out_dir / (name + ".actual.png")).string() +
                       " and run tests/accept-golden",
            1.0, 255};
  }
  RgbaImage diff;
  GoldenResult result = compare_images(load_image_rgba(reference), actual, tolerance, &diff);
  if (!result.passed) {
    save_png(actual, out_dir / (name + ".actual.png"));
    if (!diff.empty()) save_png(diff, out_dir / (name + ".diff.png"));
    result.message += "; wrote " + (out_dir / (name + ".actual.png")).string() + " and .diff.png";
  }
  return result;
}

}  // namespace likeness::test
