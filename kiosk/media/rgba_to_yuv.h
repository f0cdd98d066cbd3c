#pragma once
// RGBA8 frames to the planar YUV 4:2:0 that H.264 takes, in BT.601 limited range (the matrix and
// range libswscale's RGB to YUV conversion uses by default, so files look as they did when
// Mp4Writer converted with it). Written here because libswscale has no direct RGBA to yuv420p
// path: its general scaler took 1.8 ms a 720x720 frame, 4.6% of a 4x-MSAA export's CPU
// (docs/performance.md); this takes a fraction of that.
#include <cstdint>

namespace likeness::media {

struct YuvPlanes {
  uint8_t* y;
  uint8_t* u;
  uint8_t* v;
  int y_stride, u_stride, v_stride;  // bytes per row
};

// `rgba`: width x height pixels, rows top-down, width * 4 bytes per row; width and height even.
// Each chroma sample is the mean of its 2 x 2 pixels (centred between them).
void rgba_to_yuv420p(const uint8_t* rgba, int width, int height, const YuvPlanes& out);

}  // namespace likeness::media
