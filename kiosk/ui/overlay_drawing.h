#pragma once
// Marks and text the editors draw over their picture (points_editor over the photo,
// landmark_editor over the projector's image): one rounding of positions to pixels and one way
// of writing labels, so both editors look and read alike. Colours are in the image's channel
// order (the points editor draws BGR, the landmark editor RGBA).
#include <cmath>
#include <string>

#include <opencv2/core.hpp>

namespace likeness::ui {

// A sub-pixel position to the nearest pixel.
inline cv::Point to_pixel(double x, double y) { return {int(std::lround(x)), int(std::lround(y))}; }
inline cv::Point to_pixel(cv::Point2d p) { return to_pixel(p.x, p.y); }

// Anti-aliased text with its baseline starting at `at`. `outline`: a dark 3 px halo under it,
// which keeps text readable over a photo (a plain dark background does not need it).
void put_label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour, double size,
               bool outline);

// The ring around the selected point or cross.
void draw_selection_ring(cv::Mat& image, cv::Point centre, int radius, const cv::Scalar& colour);

}  // namespace likeness::ui
