#pragma once
// Image files in and out of the project (OpenCV codecs). Pixels are 8-bit RGBA, rows top-down.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace likeness {

struct RgbaImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4, R G B A

  bool empty() const { return width == 0 || height == 0; }
};

// Loads any image OpenCV reads (grey, RGB, RGBA; 8 or 16 bit) as RGBA8. Throws likeness::Error
// naming the file when it is missing, unreadable or not an image.
RgbaImage load_image_rgba(const std::filesystem::path& path);

// Writes a PNG atomically (temporary file, then rename). Throws likeness::Error on failure.
void save_png(const RgbaImage& image, const std::filesystem::path& path);

// A UV test texture: `cells` x `cells` checker whose cells are tinted by their (u, v) so that
// orientation and seams are visible in renders.
RgbaImage make_uv_checker(uint32_t size, uint32_t cells);

}  // namespace likeness
