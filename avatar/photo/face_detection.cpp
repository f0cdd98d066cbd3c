#include "avatar/photo/face_detection.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <dlib/opencv/cv_image.h>
#include <opencv2/imgproc.hpp>

#include "avatar/capture/shape_model_impl.h"
#include "avatar/common/error.h"
#include "avatar/photo/frontal_detector.h"

namespace likeness::photo {

namespace {

// The faces dlib finds in `grey` reduced so that its longest side is at most `longest_side`
// (never enlarged), boxes in the full photo's pixels; `scale` is the reduction used.
std::vector<dlib::rectangle> find_faces(const cv::Mat& grey, int longest_side, double& scale) {
  scale = std::min(1.0, double(longest_side) / double(std::max(grey.cols, grey.rows)));
  cv::Mat reduced = grey;
  if (scale < 1.0) cv::resize(grey, reduced, cv::Size(), scale, scale, cv::INTER_AREA);
  dlib::frontal_face_detector detector = frontal_face_detector();
  std::vector<dlib::rectangle> faces = detector(dlib::cv_image<unsigned char>(reduced));
  // A box's edges (dlib's right and bottom are inclusive) carried back to the photo's pixels.
  const auto up = [&](long edge) { return long(std::lround(double(edge) / scale)); };
  for (dlib::rectangle& box : faces)
    box = dlib::rectangle(up(box.left()), up(box.top()), up(box.right() + 1) - 1, up(box.bottom() + 1) - 1);
  return faces;
}

}  // namespace

DetectedFace detect_face(const cv::Mat& photo, const capture::ShapeModel& model, const std::string& source_name,
                         const DetectionSearch& search) {
  cv::Mat grey;
  cv::cvtColor(photo, grey, cv::COLOR_BGR2GRAY);
  // dlib's HOG window finds faces from about 70 px up at scale 1. A portrait's face is a large
  // part of it, so the reduced copy nearly always suffices; the predictor then runs on the
  // full-resolution photo, so the points keep its detail.
  double scale = 1;
  std::vector<dlib::rectangle> faces = find_faces(grey, search.quick_side, scale);
  if (faces.empty() && scale < std::min(1.0, double(search.full_side) / double(std::max(grey.cols, grey.rows))))
    faces = find_faces(grey, search.full_side, scale);
  DetectedFace out;
  out.faces_found = int(faces.size());
  out.search_scale = scale;
  if (faces.empty())
    throw Error("no face found in '" + source_name +
                "' (dlib's frontal detector needs a face looking at the camera, at least " +
                std::to_string(kMinFaceSize) + " px wide); place the points by hand with --points");
  const dlib::rectangle box =
      *std::max_element(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.area() < b.area(); });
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
