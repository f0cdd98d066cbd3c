#include "avatar/photo/face_detection.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>
#include <opencv2/imgproc.hpp>

#include "avatar/capture/shape_model_impl.h"
#include "avatar/common/error.h"

namespace likeness::photo {

DetectedFace detect_face(const cv::Mat& photo, const capture::ShapeModel& model, const std::string& source_name) {
  cv::Mat grey;
  cv::cvtColor(photo, grey, cv::COLOR_BGR2GRAY);
  // dlib's HOG window finds faces from about 70 px up at scale 1. Photos larger than 1024 px
  // are searched at a reduced scale (a face is a large part of a portrait, and the detector's
  // time grows with the pixel count); the predictor then runs at full resolution.
  const double scale = std::min(1.0, 1024.0 / double(std::max(grey.cols, grey.rows)));
  cv::Mat small;
  cv::resize(grey, small, cv::Size(), scale, scale, cv::INTER_AREA);
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  const dlib::cv_image<unsigned char> small_image(small);
  std::vector<dlib::rectangle> faces = detector(small_image);
  DetectedFace out;
  out.faces_found = int(faces.size());
  if (faces.empty())
    throw Error("no face found in '" + source_name +
                "' (dlib's frontal detector needs a face looking at the camera, at least " +
                std::to_string(kMinFaceSize) + " px wide); place the points by hand with --points");
  const dlib::rectangle largest =
      *std::max_element(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.area() < b.area(); });
  const auto up = [&](long v) { return long(std::lround(double(v) / scale)); };
  const dlib::rectangle box(up(largest.left()), up(largest.top()), up(largest.right()), up(largest.bottom()));
  out.box = cv::Rect(int(box.left()), int(box.top()), int(box.width()), int(box.height()));
  if (faces.size() > 1)
    out.warnings.push_back(std::to_string(faces.size()) + " faces found in '" + source_name +
                           "'; the largest is used (" + std::to_string(box.width()) + " px wide at " +
                           std::to_string(box.left()) + "," + std::to_string(box.top()) + ")");
  std::array<float, 2 * 68> xy{};
  const dlib::cv_image<unsigned char> image(grey);
  model.impl().predict(image, box, xy);
  for (int i = 0; i < 68; ++i) out.ibug.row(i) << double(xy[size_t(2 * i)]), double(xy[size_t(2 * i + 1)]);
  // The face's size is its landmarks' width, ear to ear along the jaw (dlib's box is tighter:
  // about 0.8 of it, and varies with the detector's scale step).
  const double width = out.ibug.col(0).maxCoeff() - out.ibug.col(0).minCoeff();
  out.width = width;
  if (width < kMinFaceSize)
    throw Error("the face in '" + source_name + "' is " + std::to_string(int(std::lround(width))) +
                " px wide; at least " + std::to_string(kMinFaceSize) + " px are needed for an avatar");
  if (width < kSmallFaceSize)
    out.warnings.push_back("the face in '" + source_name + "' is only " + std::to_string(int(std::lround(width))) +
                           " px wide (under " + std::to_string(kSmallFaceSize) +
                           "): the avatar's texture will be soft and the points less exact");
  return out;
}

}  // namespace likeness::photo
