#pragma once
// Reading the photograph an avatar is built from. Cameras and editors produce more than plain
// RGB: the loader turns each into an upright 8-bit colour image and says what it did.
//   - EXIF orientation (JPEG): applied, so points and texture are those of the photo as shown.
//   - grey: accepted (a grey avatar), with a warning.
//   - CMYK / YCCK JPEG: converted to RGB by the decoder, with a note.
//   - alpha: dropped (composited on nothing: the colour channels are kept), with a warning.
//   - 16-bit: scaled to 8 bits.
//   - too large: refused from the header alone (before decoding), above kMaxPhotoPixels.
//   - empty, truncated or not an image: likeness::Error naming the file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace likeness::photo {

// 64 Mpixel (8000 x 8000): a 20000 x 20000 photo would need 1.2 GB decoded; faces need far less.
constexpr uint64_t kMaxPhotoPixels = 64ull * 1000 * 1000;

struct Photo {
  cv::Mat bgr;                        // CV_8UC3, upright
  std::vector<std::string> warnings;  // what the loader changed, for the user
};

// What the file's header says, without decoding the pixels (PNG and JPEG; others: zeros).
struct PhotoHeader {
  std::string format;  // "png", "jpeg" or "" (left to the decoder)
  uint32_t width = 0, height = 0;
  int channels = 0;    // PNG: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA, palette 3; JPEG: components
};
PhotoHeader read_photo_header(const std::string& bytes);

Photo load_photo(const std::filesystem::path& path);
Photo decode_photo(const std::string& bytes, const std::string& source_name);

}  // namespace likeness::photo
