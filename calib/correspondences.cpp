#include "calib/correspondences.h"

namespace likeness::calib {

std::vector<Correspondence> make_correspondences(const DecodeResult& decode, const SurfaceView& camera_view,
                                                 int stride) {
  std::vector<Correspondence> out;
  const int h = std::min(decode.projector.rows, camera_view.height);
  const int w = std::min(decode.projector.cols, camera_view.width);
  for (int y = 0; y < h; y += stride)
    for (int x = 0; x < w; x += stride) {
      if (!decode.valid.at<uint8_t>(y, x) || !camera_view.hit(x, y)) continue;
      const auto p = decode.projector.at<cv::Vec2f>(y, x);
      out.push_back({Vec2(x, y), Vec2(p[0], p[1]), camera_view.point[camera_view.index(x, y)]});
    }
  return out;
}

}  // namespace likeness::calib
