// Draws docs/avatar-points.png: the prototype face (front view, wireframe) with the 38 feature
// points, numbered in the points file's order, coloured by group. Run:
//   build/tests/photo/photo_points_figure docs/avatar-points.png
#include <cstdio>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/mesh/mesh.h"
#include "avatar/photo/feature_points.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: photo_points_figure OUT.png\n");
    return 2;
  }
  using namespace likeness;
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  const int size = 800;
  const double scale = size / 19.0;  // the face spans about 16 cm x 18 cm
  const auto to_px = [&](const glm::vec3& p) {
    return cv::Point2d(size / 2.0 + p.x * scale, size / 2.0 - (p.y + 0.55) * scale);
  };
  cv::Mat image(size, size + 270, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const auto& t : face.triangles)
    for (int k = 0; k < 3; ++k)
      cv::line(image, to_px(face.positions[t[size_t(k)]]), to_px(face.positions[t[size_t((k + 1) % 3)]]),
               cv::Scalar(215, 215, 215), 1, cv::LINE_AA);
  const cv::Scalar group_colour[] = {{40, 90, 200}, {30, 140, 30}, {200, 80, 20}, {150, 40, 150}, {20, 20, 200}};
  const auto group = [](int i) { return i < 9 ? 0 : i < 15 ? 1 : i < 23 ? 2 : i < 28 ? 3 : 4; };
  const auto& d = photo::feature_definitions();
  for (int i = 0; i < photo::kFeatureCount; ++i) {
    const cv::Point2d p = to_px(face.positions[d[size_t(i)].prototype_vertex]);
    const cv::Scalar c = group_colour[group(i)];
    cv::circle(image, p, 6, c, cv::FILLED, cv::LINE_AA);
    cv::putText(image, std::to_string(i), p + cv::Point2d(7, -5), cv::FONT_HERSHEY_SIMPLEX, 0.45, c, 1, cv::LINE_AA);
    cv::putText(image, std::to_string(i) + " " + d[size_t(i)].name, cv::Point(size + 10, 22 + i * 20),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, c, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(argv[1], image, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
