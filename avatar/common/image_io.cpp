#include "avatar/common/image_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness {

RgbaImage load_image_rgba(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  if (bytes.empty()) throw Error("cannot load image '" + path.string() + "': the file is empty");
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat decoded = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
  if (decoded.empty())
    throw Error("cannot load image '" + path.string() + "': not an image OpenCV can decode, or truncated");
  if (decoded.depth() == CV_16U) decoded.convertTo(decoded, CV_8U, 1.0 / 257.0);
  if (decoded.depth() != CV_8U)
    throw Error("cannot load image '" + path.string() + "': unsupported sample format");
  cv::Mat rgba;
  switch (decoded.channels()) {
    case 1: cv::cvtColor(decoded, rgba, cv::COLOR_GRAY2RGBA); break;
    case 3: cv::cvtColor(decoded, rgba, cv::COLOR_BGR2RGBA); break;
    case 4: cv::cvtColor(decoded, rgba, cv::COLOR_BGRA2RGBA); break;
    default: throw Error("cannot load image '" + path.string() + "': unsupported channel count");
  }
  RgbaImage image;
  image.width = static_cast<uint32_t>(rgba.cols);
  image.height = static_cast<uint32_t>(rgba.rows);
  image.pixels.assign(rgba.datastart, rgba.dataend);
  return image;
}

void save_png(const RgbaImage& image, const std::filesystem::path& path) {
  if (image.empty() || image.pixels.size() != size_t(image.width) * image.height * 4)
    throw Error("cannot save '" + path.string() + "': the image is empty or inconsistent");
  const cv::Mat rgba(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC4,
                     const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgra, png)) throw Error("PNG encoding failed for '" + path.string() + "'");
  write_bytes_atomically(path, png);
}

RgbaImage make_uv_checker(uint32_t size, uint32_t cells) {
  RgbaImage image;
  image.width = image.height = size;
  image.pixels.resize(size_t(size) * size * 4);
  for (uint32_t y = 0; y < size; ++y) {
    for (uint32_t x = 0; x < size; ++x) {
      const uint32_t cx = x * cells / size, cy = y * cells / size;
      const bool dark = ((cx + cy) & 1u) != 0;
      const float u = (float(cx) + 0.5f) / float(cells), v = (float(cy) + 0.5f) / float(cells);
      const float shade = dark ? 0.35f : 1.0f;
      uint8_t* p = &image.pixels[(size_t(y) * size + x) * 4];
      p[0] = static_cast<uint8_t>(255.0f * shade * (0.3f + 0.7f * u));
      p[1] = static_cast<uint8_t>(255.0f * shade * (0.3f + 0.7f * v));
      p[2] = static_cast<uint8_t>(255.0f * shade * 0.6f);
      p[3] = 255;
    }
  }
  return image;
}

}  // namespace likeness
