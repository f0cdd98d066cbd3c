#include "kiosk/ui/overlay_drawing.h"

#include <opencv2/imgproc.hpp>

namespace likeness::ui {

void put_label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour, double size,
               bool outline) {
  if (outline) {
    // Black in every colour channel, opaque when the image has alpha.
    const cv::Scalar dark = image.channels() == 4 ? cv::Scalar(0, 0, 0, 255) : cv::Scalar(0, 0, 0);
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, size, dark, 3, cv::LINE_AA);
  }
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, size, colour, 1, cv::LINE_AA);
}

void draw_selection_ring(cv::Mat& image, cv::Point centre, int radius, const cv::Scalar& colour) {
  cv::circle(image, centre, radius, colour, 1, cv::LINE_AA);
}

}  // namespace likeness::ui
