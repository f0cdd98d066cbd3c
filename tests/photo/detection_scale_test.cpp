// Face detection on a reduced copy (avatar/photo/face_detection.h): a face in a large photo is
// found on the quick, reduced search and its points (predicted on the full-resolution photo)
// agree with the points of the same face at its original size; a face too small for the reduced
// copy is found by the fallback search, and only by it (negative control). The embedded
// detector is byte for byte dlib's own.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include <dlib/image_processing/frontal_face_detector.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "avatar/capture/shape_model.h"
#include "avatar/common/error.h"
#include "avatar/photo/face_detection.h"
#include "avatar/photo/feature_points.h"
#include "avatar/photo/frontal_detector.h"
#include "avatar/photo/photo_file.h"
#include "tests/support/expect_error.h"

namespace likeness::photo {
namespace {

cv::Mat astronaut() {
  return load_photo(std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/photo/default/astronaut.png").bgr;
}

const capture::ShapeModel& model() {
  static const std::shared_ptr<const capture::ShapeModel> loaded = capture::ShapeModel::load();
  return *loaded;
}

// The paper's 38 points of a detection, in the pixels of a photo `factor` times smaller.
Eigen::Matrix<double, kFeatureCount, 2> points38(const DetectedFace& face, double factor) {
  return features_from_ibug68(face.ibug / factor, 1u << 16, 1u << 16).xy;
}

TEST(FaceDetection, EmbeddedDetectorIsDlibsOwn) {
  std::ostringstream fresh;
  dlib::serialize(dlib::get_frontal_face_detector(), fresh);
  const std::string expected = fresh.str();
  const std::span<const unsigned char> embedded = frontal_detector_bytes();
  ASSERT_EQ(embedded.size(), expected.size());
  EXPECT_TRUE(std::equal(embedded.begin(), embedded.end(), expected.begin(),
                         [](unsigned char a, char b) { return a == static_cast<unsigned char>(b); }));
}

// A face in a large photo: the astronaut enlarged 2x (the 1024 px photo of the build target)
// and 3x. Its 38 points, brought back to the original's pixels, against the original's.
// Measured (lavapipe box, dlib 19.24): max 1.25 px (2x) and 1.49 px (3x), mean 0.5 and 0.4 px;
// the full-resolution search of the 2x photo itself differs from the original by max 1.18 px,
// mean 0.52: the reduced search adds about what a change of scale alone does.
TEST(FaceDetection, LargePhotoIsSearchedReducedAndKeepsItsPoints) {
  const cv::Mat original = astronaut();  // 512 x 512, face about 92 px
  const DetectedFace reference = detect_face(original, model(), "astronaut");
  EXPECT_EQ(reference.search_scale, 1.0);
  for (const double factor : {2.0, 3.0}) {
    cv::Mat large;
    cv::resize(original, large, cv::Size(), factor, factor, cv::INTER_CUBIC);
    const DetectedFace quick = detect_face(large, model(), "astronaut enlarged");
    EXPECT_NEAR(quick.search_scale, double(kQuickSearchSide) / large.cols, 1e-12) << "the quick search found it";
    EXPECT_EQ(quick.faces_found, 1) << factor;
    const Eigen::VectorXd moved = (points38(quick, factor) - points38(reference, 1.0)).rowwise().norm();
    EXPECT_LT(moved.maxCoeff(), 2.0) << "x" << factor << ": a point moved by " << moved.maxCoeff() << " px of the original";
    EXPECT_LT(moved.mean(), 0.75) << "x" << factor;
    // Negative control: the same points scaled wrongly (as if the box were not carried back to
    // the photo's pixels) fail the same tolerance.
    const Eigen::VectorXd wrong = (points38(quick, factor * 1.05) - points38(reference, 1.0)).rowwise().norm();
    EXPECT_GT(wrong.maxCoeff(), 2.0) << factor;
  }
}

// A face too small for the reduced copy: the astronaut at 0.8 (face about 74 px) in the middle
// of a 1024 px photo is 46 px in the 640 px copy, under the detector's 80 px window; the
// fallback searches the photo itself and finds it where it finds it in the unpadded photo.
TEST(FaceDetection, SmallFaceInLargePhotoIsFoundByTheFallback) {
  cv::Mat small;
  cv::resize(astronaut(), small, cv::Size(), 0.8, 0.8, cv::INTER_AREA);  // 410 x 410
  const DetectedFace reference = detect_face(small, model(), "small");
  // A multiple of dlib's 8 px HOG cell, so the cells fall on the same pixels as in `small`.
  const int border = (1024 - small.cols) / 2 / 8 * 8;
  cv::Mat padded;
  cv::copyMakeBorder(small, padded, border, 1024 - small.cols - border, border, 1024 - small.cols - border,
                     cv::BORDER_REPLICATE);
  ASSERT_EQ(padded.cols, 1024);
  const DetectedFace found = detect_face(padded, model(), "padded");
  EXPECT_EQ(found.search_scale, 1.0) << "found by the full-resolution fallback";
  const double moved = (points38(found, 1.0).array() - double(border) - points38(reference, 1.0).array())
                           .matrix().rowwise().norm().maxCoeff();
  EXPECT_LT(moved, 0.5) << "a point moved by " << moved << " px";
  // The small-face warning stays (the replicated border may add a "faces found" one).
  EXPECT_TRUE(std::any_of(found.warnings.begin(), found.warnings.end(), [](const std::string& w) {
    return w.find("px wide (under 100)") != std::string::npos;
  })) << found.warnings.size() << " warnings";
  // Negative control: without the fallback (both searches at 640 px) there is no face.
  ASSERT_ERROR_CONTAINS(detect_face(padded, model(), "padded", {kQuickSearchSide, kQuickSearchSide}),
                        "no face found in 'padded'")
      << "the reduced copy alone found the small face: the fallback is not what this test shows";
}

}  // namespace
}  // namespace likeness::photo
