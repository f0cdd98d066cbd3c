#pragma once
// A photo and 38 feature points planted from the prototype itself (its feature vertices placed
// on the photo by a known scale), shared by the editor's unit tests and its window test: with
// these the fitted mesh is the prototype scaled, so every number the tests check is known.
#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/mesh/mesh.h"
#include "avatar/photo/face_fit.h"
#include "avatar/photo/feature_points.h"

namespace likeness::test {

constexpr uint32_t kPlantedWidth = 400, kPlantedHeight = 480;
constexpr double kPlantedCmPerPixel = 0.05;  // prototype (about 15 cm wide) -> about 300 px

inline const mesh::Mesh& planted_prototype() {
  static const mesh::Mesh mesh = mesh::load_mesh(mesh::prototype_mesh_path());
  return mesh;
}

inline photo::FeaturePoints planted_points() {
  const photo::PhotoFrame frame{kPlantedWidth, kPlantedHeight, kPlantedCmPerPixel};
  const Eigen::MatrixX2d proto = photo::prototype_feature_xy(planted_prototype());
  photo::FeaturePoints p;
  p.image_width = kPlantedWidth;
  p.image_height = kPlantedHeight;
  p.source = "planted";
  for (int i = 0; i < photo::kFeatureCount; ++i) p.xy.row(i) = frame.to_photo(proto.row(i));
  return p;
}

// A textured photo (gradient plus a grid), so that drawing over it is not drawing over nothing.
inline cv::Mat planted_photo() {
  cv::Mat bgr(int(kPlantedHeight), int(kPlantedWidth), CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x)
      bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(60 + x * 100 / bgr.cols), uchar(80 + y * 100 / bgr.rows), 120);
  for (int x = 0; x < bgr.cols; x += 40) cv::line(bgr, {x, 0}, {x, bgr.rows - 1}, cv::Scalar(90, 90, 90));
  for (int y = 0; y < bgr.rows; y += 40) cv::line(bgr, {0, y}, {bgr.cols - 1, y}, cv::Scalar(90, 90, 90));
  return bgr;
}

}  // namespace likeness::test
