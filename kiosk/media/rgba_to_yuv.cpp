#include "kiosk/media/rgba_to_yuv.h"

#include <cstddef>

namespace likeness::media {
namespace {

// BT.601 weights scaled to limited range (Y 16..235, Cb and Cr 16..240), in 1/2^16 units.
constexpr double kR = 0.299, kG = 0.587, kB = 0.114;
constexpr int fixed(double v) { return int(v * 65536.0 + (v < 0 ? -0.5 : 0.5)); }
constexpr int kYR = fixed(219.0 / 255.0 * kR), kYG = fixed(219.0 / 255.0 * kG), kYB = fixed(219.0 / 255.0 * kB);
constexpr double kCb = 224.0 / 255.0 / (2.0 * (1.0 - kB)), kCr = 224.0 / 255.0 / (2.0 * (1.0 - kR));
constexpr int kUR = fixed(-kR * kCb), kUG = fixed(-kG * kCb), kUB = fixed((1.0 - kB) * kCb);
constexpr int kVR = fixed((1.0 - kR) * kCr), kVG = fixed(-kG * kCr), kVB = fixed(-kB * kCr);
constexpr int kHalf = 1 << 15;

inline uint8_t luma(const uint8_t* p) {
  return uint8_t(((kYR * p[0] + kYG * p[1] + kYB * p[2] + kHalf) >> 16) + 16);
}

}  // namespace

void rgba_to_yuv420p(const uint8_t* rgba, int width, int height, const YuvPlanes& out) {
  const int stride = width * 4;
  for (int row = 0; row < height; row += 2) {
    const uint8_t* top = rgba + std::size_t(row) * std::size_t(stride);
    const uint8_t* bottom = top + stride;
    uint8_t* y0 = out.y + std::size_t(row) * std::size_t(out.y_stride);
    uint8_t* y1 = y0 + out.y_stride;
    uint8_t* u = out.u + std::size_t(row / 2) * std::size_t(out.u_stride);
    uint8_t* v = out.v + std::size_t(row / 2) * std::size_t(out.v_stride);
    for (int x = 0; x < width; x += 2) {
      const uint8_t* a = top + 4 * x;
      const uint8_t* b = bottom + 4 * x;
      y0[x] = luma(a);
      y0[x + 1] = luma(a + 4);
      y1[x] = luma(b);
      y1[x + 1] = luma(b + 4);
      // The block's sums: the chroma of their mean, with the 1/4 folded into the shift.
      const int r = a[0] + a[4] + b[0] + b[4], g = a[1] + a[5] + b[1] + b[5], bl = a[2] + a[6] + b[2] + b[6];
      u[x / 2] = uint8_t(((kUR * r + kUG * g + kUB * bl + (kHalf << 2)) >> 18) + 128);
      v[x / 2] = uint8_t(((kVR * r + kVG * g + kVB * bl + (kHalf << 2)) >> 18) + 128);
    }
  }
}

}  // namespace likeness::media
