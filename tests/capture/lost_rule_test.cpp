// The tracking-lost rule's checks on planted boxes and images.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "avatar/capture/lost_rule.h"

namespace likeness::capture::detail {
namespace {

const TrackerOptions kOptions;  // defaults: jump 0.25, size 0.7..1.4, outside 0.2, similarity 0.6
const Box kReference{100, 80, 220, 220};  // 120 x 140

LostCause check(const Box& now, float similarity = 0.95f) {
  return check_followed_shape(now, kReference, kReference, similarity, 360, 288, kOptions);
}

Box shifted(const Box& b, double dx, double dy) {
  return {b.left + dx, b.top + dy, b.right + dx, b.bottom + dy};
}

TEST(LostRule, ASteadyShapeIsKept) {
  EXPECT_EQ(check(kReference), LostCause::kNone);
  EXPECT_EQ(check(shifted(kReference, 20, -10)), LostCause::kNone) << "22 px < 0.25 x 120";
}

TEST(LostRule, Jumps) {
  EXPECT_EQ(check(shifted(kReference, 31, 0)), LostCause::kJump);
  EXPECT_EQ(check(shifted(kReference, 0, -31)), LostCause::kJump);
}

TEST(LostRule, CollapseAndExplosion) {
  EXPECT_EQ(check({140, 100, 180, 200}), LostCause::kSize) << "width collapsed to 40";
  EXPECT_EQ(check({110, 140, 210, 160}), LostCause::kSize) << "height collapsed to 20";
  EXPECT_EQ(check({70, 40, 250, 260}), LostCause::kSize) << "width 180 = 1.5 x";
}

TEST(LostRule, LeavingTheImage) {
  const Box reference{280, 80, 400, 220};  // 40 of 120 px outside: a third
  EXPECT_EQ(check_followed_shape(reference, reference, reference, 0.95f, 360, 288, kOptions),
            LostCause::kOutside);
  EXPECT_NEAR(fraction_outside(reference, 360, 288), 1.0 / 3.0, 1e-9);
  EXPECT_EQ(fraction_outside(kReference, 360, 288), 0.0);
}

TEST(LostRule, Appearance) {
  EXPECT_EQ(check(kReference, 0.59f), LostCause::kAppearance);
  EXPECT_EQ(check(kReference, 0.61f), LostCause::kNone);
}

cv::Mat planted_face_image() {
  cv::Mat image(288, 360, CV_8UC1, cv::Scalar(90));
  cv::ellipse(image, {160, 150}, {60, 75}, 0, 0, 360, cv::Scalar(180), cv::FILLED);
  cv::circle(image, {135, 125}, 9, cv::Scalar(30), cv::FILLED);
  cv::circle(image, {185, 125}, 9, cv::Scalar(30), cv::FILLED);
  cv::ellipse(image, {160, 195}, {25, 8}, 0, 0, 360, cv::Scalar(60), cv::FILLED);
  return image;
}

TEST(FacePatch, SimilarityOfSameMovedAndBlankImages) {
  const cv::Mat image = planted_face_image();
  const Box box{100, 75, 220, 225};
  const std::vector<float> patch = face_patch(image, box);
  ASSERT_EQ(patch.size(), size_t(kPatchSize * kPatchSize));
  EXPECT_NEAR(patch_similarity(patch, patch), 1.0f, 1e-5f);

  cv::Mat brighter;
  image.convertTo(brighter, -1, 0.8, 30.0);
  EXPECT_NEAR(patch_similarity(face_patch(brighter, box), patch), 1.0f, 0.02f)
      << "correlation ignores gain and offset";

  EXPECT_LT(patch_similarity(face_patch(image, shifted(box, 100, 0)), patch), 0.6f)
      << "the box no longer on the face";

  const cv::Mat black(288, 360, CV_8UC1, cv::Scalar(0));
  const std::vector<float> flat = face_patch(black, box);
  for (const float v : flat) ASSERT_EQ(v, 0.0f);
  EXPECT_EQ(patch_similarity(flat, patch), 0.0f) << "a flat patch matches nothing";
  EXPECT_EQ(patch_similarity(face_patch(image, {400, 300, 500, 400}), patch), 0.0f)
      << "a box outside the image";
}

TEST(BoxRelation, ReproducesTheDetectionBox) {
  const Box detection{90, 60, 230, 200};
  const Box landmarks{100, 80, 220, 225};
  const BoxRelation relation = BoxRelation::between(detection, landmarks);
  const Box again = relation.apply(landmarks);
  EXPECT_NEAR(again.left, detection.left, 1e-9);
  EXPECT_NEAR(again.bottom, detection.bottom, 1e-9);
  const Box moved = relation.apply(shifted(landmarks, 12, -5));
  EXPECT_NEAR(moved.left, detection.left + 12, 1e-9);
  EXPECT_NEAR(moved.top, detection.top - 5, 1e-9);
}

}  // namespace
}  // namespace likeness::capture::detail
