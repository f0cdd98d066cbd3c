#include "avatar/photo/frontal_detector.h"

#include <istream>
#include <streambuf>

#include "avatar/common/error.h"

namespace likeness::photo {
namespace detail {
extern const unsigned char kFrontalDetectorBytes[];
extern const std::size_t kFrontalDetectorSize;
}  // namespace detail

namespace {

// A read-only stream over the embedded bytes (no copy into a std::string).
struct MemoryBuffer : std::streambuf {
  explicit MemoryBuffer(std::span<const unsigned char> bytes) {
    char* begin = const_cast<char*>(reinterpret_cast<const char*>(bytes.data()));  // never written through
    setg(begin, begin, begin + bytes.size());
  }
};

dlib::frontal_face_detector deserialise_embedded() {
  MemoryBuffer buffer(frontal_detector_bytes());
  std::istream in(&buffer);
  dlib::frontal_face_detector detector;
  try {
    dlib::deserialize(detector, in);
  } catch (const std::exception& e) {  // only a broken build could get here
    throw Error(std::string("the embedded dlib face detector cannot be read: ") + e.what());
  }
  return detector;
}

}  // namespace

std::span<const unsigned char> frontal_detector_bytes() {
  return {detail::kFrontalDetectorBytes, detail::kFrontalDetectorSize};
}

dlib::frontal_face_detector frontal_face_detector() {
  static const dlib::frontal_face_detector detector = deserialise_embedded();
  return detector;
}

}  // namespace likeness::photo
