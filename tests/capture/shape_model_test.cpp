// ShapeModel against dlib's own shape_predictor (the CPU reference): on real frames and boxes,
// its sub-pixel points must round to dlib's integer points. Plus the model file's errors.
#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv/cv_image.h>

#include <array>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "avatar/capture/shape_model.h"
#include "avatar/capture/shape_model_impl.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "grid_data.h"
#include "tests/support/expect_error.h"

namespace likeness::capture {
namespace {

namespace fs = std::filesystem;

class ShapeModelVsDlib : public test::GridDataTest {};

TEST_F(ShapeModelVsDlib, SubPixelPointsRoundToDlibsPoints) {
  const std::shared_ptr<const ShapeModel> ours = ShapeModel::load();
  dlib::shape_predictor reference;
  dlib::deserialize(kDefaultShapeModelPath) >> reference;
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();

  cv::VideoCapture in(test::grid_video("pbbc6p").string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  cv::Mat frame, grey;
  int compared = 0;
  int fractional = 0;
  for (int f = 0; in.read(frame); ++f) {
    if (f % 15 != 0) continue;
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    const dlib::cv_image<unsigned char> image(grey);
    const std::vector<dlib::rectangle> faces = detector(image);
    ASSERT_EQ(faces.size(), 1u) << "frame " << f;
    // The detector's box, and a shifted and grown one like those derived from landmarks.
    for (const dlib::rectangle& box : {faces[0], dlib::rectangle(faces[0].left() - 7, faces[0].top() + 4,
                                                                 faces[0].right() + 9, faces[0].bottom() + 6)}) {
      const dlib::full_object_detection expected = reference(image, box);
      std::array<float, 2 * kPointCount> xy{};
      ours->impl().predict(image, box, xy);
      for (int p = 0; p < kPointCount; ++p) {
        const dlib::point q = expected.part(unsigned(p));
        EXPECT_LE(std::abs(xy[size_t(2 * p)] - float(q.x())), 0.5f + 1e-3f) << "frame " << f << " point " << p;
        EXPECT_LE(std::abs(xy[size_t(2 * p + 1)] - float(q.y())), 0.5f + 1e-3f) << "frame " << f << " point " << p;
        fractional += std::abs(xy[size_t(2 * p)] - std::round(xy[size_t(2 * p)])) > 0.05f;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 5 * 2 * kPointCount);
  EXPECT_GT(fractional, compared / 2) << "most points are between pixels";
}

TEST(ShapeModelFile, MissingAndWrongFilesAreNamedErrors) {
  const fs::path dir = test::fresh_output_dir("shape_model_file");
  EXPECT_ERROR_CONTAINS(ShapeModel::load(dir / "missing.dat"), "missing.dat' not found") << "loaded a missing file";
  const fs::path garbage = dir / "garbage.dat";
  write_file_atomically(garbage, [](std::ostream& out) { out << "this is not a dlib model\n"; });
  EXPECT_ERROR_CONTAINS(ShapeModel::load(garbage), "garbage.dat'") << "loaded a text file";
}

}  // namespace
}  // namespace likeness::capture
