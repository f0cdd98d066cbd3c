#include "avatar/photo/photo_file.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::photo {
namespace {

uint32_t big_endian(const std::string& b, size_t at, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | uint8_t(b[at + size_t(i)]);
  return v;
}

PhotoHeader png_header(const std::string& b) {
  PhotoHeader h;
  h.format = "png";
  if (b.size() < 26 || b.compare(12, 4, "IHDR") != 0) return h;
  h.width = big_endian(b, 16, 4);
  h.height = big_endian(b, 20, 4);
  switch (uint8_t(b[25])) {  // colour type
    case 0: h.channels = 1; break;
    case 4: h.channels = 2; break;
    case 2: case 3: h.channels = 3; break;
    case 6: h.channels = 4; break;
    default: break;
  }
  return h;
}

PhotoHeader jpeg_header(const std::string& b) {
  PhotoHeader h;
  h.format = "jpeg";
  size_t at = 2;
  while (at + 4 <= b.size()) {
    if (uint8_t(b[at]) != 0xFF) return h;
    const uint8_t marker = uint8_t(b[at + 1]);
    if (marker == 0xFF) { ++at; continue; }  // fill byte
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) { at += 2; continue; }
    const uint32_t length = big_endian(b, at + 2, 2);
    // Start of frame: baseline, progressive, lossless... (not DHT C4, JPG C8, DAC CC).
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      if (at + 10 > b.size()) return h;
      h.height = big_endian(b, at + 5, 2);
      h.width = big_endian(b, at + 7, 2);
      h.channels = uint8_t(b[at + 9]);
      return h;
    }
    if (marker == 0xDA) return h;  // scan data before any frame header: leave it to the decoder
    at += 2 + length;
  }
  return h;
}

}  // namespace

PhotoHeader read_photo_header(const std::string& bytes) {
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return png_header(bytes);
  if (bytes.size() >= 3 && uint8_t(bytes[0]) == 0xFF && uint8_t(bytes[1]) == 0xD8) return jpeg_header(bytes);
  return {};
}

Photo decode_photo(const std::string& bytes, const std::string& source_name) {
  const std::string what = "cannot load photo '" + source_name + "': ";
  if (bytes.empty()) throw Error(what + "the file is empty");
  const PhotoHeader header = read_photo_header(bytes);
  if (uint64_t(header.width) * header.height > kMaxPhotoPixels)
    throw Error(what + "it is " + std::to_string(header.width) + "x" + std::to_string(header.height) +
                " pixels; at most " + std::to_string(kMaxPhotoPixels / 1000000) +
                " Mpixel (8000x8000) are accepted: scale it down");
  // libjpeg decodes a cut-off file with a warning and grey rows; a complete one ends with EOI
  // (a few bytes of padding after it are common).
  if (header.format == "jpeg") {
    const size_t end_marker = bytes.rfind("\xFF\xD9");
    if (end_marker == std::string::npos || end_marker + 2 + 64 < bytes.size())
      throw Error(what + "the JPEG data is truncated (no end-of-image marker)");
  }
  Photo photo;
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  // IMREAD_COLOR applies the EXIF orientation and converts grey, CMYK and alpha to BGR;
  // ANYDEPTH keeps 16 bits so they can be scaled rather than clipped.
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(encoded, cv::IMREAD_COLOR | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception& e) {
    throw Error(what + "the decoder failed (" + e.err + ")");
  }
  if (decoded.empty()) throw Error(what + "not an image OpenCV can decode, or truncated");
  if (uint64_t(decoded.cols) * uint64_t(decoded.rows) > kMaxPhotoPixels)
    throw Error(what + "it is " + std::to_string(decoded.cols) + "x" + std::to_string(decoded.rows) +
                " pixels; at most " + std::to_string(kMaxPhotoPixels / 1000000) + " Mpixel are accepted");
  if (decoded.depth() == CV_16U) decoded.convertTo(decoded, CV_8U, 1.0 / 257.0);
  else if (decoded.depth() != CV_8U) decoded.convertTo(decoded, CV_8U);
  photo.bgr = decoded;
  if (header.format == "jpeg") {
    if (header.channels == 1) photo.warnings.push_back("the photo is greyscale: the avatar will be grey");
    if (header.channels == 4) photo.warnings.push_back("the photo is CMYK: converted to RGB");
  } else if (header.format == "png") {
    if (header.channels == 1 || header.channels == 2)
      photo.warnings.push_back("the photo is greyscale: the avatar will be grey");
    if (header.channels == 2 || header.channels == 4)
      photo.warnings.push_back("the photo has an alpha channel: ignored (the colour is kept)");
  }
  // A decoded image smaller than its header says was cut short; libpng/libjpeg fill the rest.
  if (header.width != 0 && (uint32_t(decoded.cols) != header.width || uint32_t(decoded.rows) != header.height) &&
      !(uint32_t(decoded.cols) == header.height && uint32_t(decoded.rows) == header.width))
    throw Error(what + "the decoded size differs from the header's (truncated or corrupt)");
  return photo;
}

Photo load_photo(const std::filesystem::path& path) { return decode_photo(read_file(path), path.string()); }

}  // namespace likeness::photo
