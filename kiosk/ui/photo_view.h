#pragma once
// Where a photo sits in a view of another size: scaled uniformly to fit and centred. Shared by
// the drawing (photo pixels to view pixels) and the mouse (view pixels back to photo pixels),
// so that what the user clicks is what was drawn there.
#include <algorithm>

#include <opencv2/core/types.hpp>

namespace likeness::ui {

struct PhotoView {
  double scale = 1.0;          // view pixels per photo pixel
  double offset_x = 0.0, offset_y = 0.0;  // view position of the photo's top-left corner

  // Pixel centres map to pixel centres: photo pixel (0, 0) covers [0, 1) and lands at
  // offset + [0, scale).
  cv::Point2d to_view(cv::Point2d photo) const { return {photo.x * scale + offset_x, photo.y * scale + offset_y}; }
  cv::Point2d to_photo(cv::Point2d view) const { return {(view.x - offset_x) / scale, (view.y - offset_y) / scale}; }

  static PhotoView fit(int photo_width, int photo_height, int view_width, int view_height) {
    PhotoView v;
    if (photo_width <= 0 || photo_height <= 0 || view_width <= 0 || view_height <= 0) return v;
    v.scale = std::min(double(view_width) / photo_width, double(view_height) / photo_height);
    v.offset_x = 0.5 * (view_width - photo_width * v.scale);
    v.offset_y = 0.5 * (view_height - photo_height * v.scale);
    return v;
  }
};

// The scale at which a photo's window fits on a monitor: the photo fills at most 90% of the
// monitor's width and height (room for a title bar and panels), and a small photo is enlarged
// at most 2x (points are placed more exactly on a bigger picture; more only blurs).
inline double window_scale_for(int photo_width, int photo_height, int monitor_width, int monitor_height) {
  if (photo_width <= 0 || photo_height <= 0 || monitor_width <= 0 || monitor_height <= 0) return 1.0;
  const double fit = std::min(0.9 * monitor_width / photo_width, 0.9 * monitor_height / photo_height);
  return std::min(fit, 2.0);
}

}  // namespace likeness::ui
