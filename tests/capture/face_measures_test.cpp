// Inner-lip opening and inter-ocular distance on a planted face, upright and rotated.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "avatar/capture/clip_track.h"
#include "avatar/capture/face_measures.h"

namespace likeness::capture {
namespace {

// Eye centres at (100, 100) and (150, 100) (IOD 50), upper inner lip at y = 200, lower at 210,
// everything rotated by `degrees` about (120, 150) and shifted.
std::vector<float> planted_face(double degrees) {
  std::vector<float> xy(2 * kPointCount, 0.0f);
  auto set = [&](int i, double x, double y) {
    xy[size_t(2 * i)] = float(x);
    xy[size_t(2 * i + 1)] = float(y);
  };
  for (int i = 0; i < kPointCount; ++i) set(i, 120, 150);
  const double eye_dx[6] = {-10, -5, 5, 10, 5, -5};
  const double eye_dy[6] = {0, -3, -3, 0, 3, 3};
  for (int k = 0; k < 6; ++k) {
    set(36 + k, 100 + eye_dx[k], 100 + eye_dy[k]);
    set(42 + k, 150 + eye_dx[k], 100 + eye_dy[k]);
  }
  set(60, 105, 205);
  set(64, 145, 205);
  set(61, 115, 200); set(62, 125, 200); set(63, 135, 200);
  set(67, 115, 210); set(66, 125, 210); set(65, 135, 210);
  const double a = degrees * std::numbers::pi / 180.0;
  for (int i = 0; i < kPointCount; ++i) {
    const double x = xy[size_t(2 * i)] - 120.0;
    const double y = xy[size_t(2 * i + 1)] - 150.0;
    set(i, 300 + std::cos(a) * x - std::sin(a) * y, 200 + std::sin(a) * x + std::cos(a) * y);
  }
  return xy;
}

TEST(FaceMeasures, UprightFace) {
  const std::vector<float> face = planted_face(0.0);
  EXPECT_NEAR(inter_ocular_distance(face), 50.0f, 1e-4f);
  EXPECT_NEAR(right_eye_centre(face).x, 300.0f - 20.0f, 1e-4f);
  EXPECT_NEAR(inner_lip_opening(face), 10.0f / 50.0f, 1e-5f);
}

TEST(FaceMeasures, RotationDoesNotChangeTheMeasures) {
  for (const double degrees : {-30.0, 15.0, 40.0}) {
    const std::vector<float> face = planted_face(degrees);
    EXPECT_NEAR(inter_ocular_distance(face), 50.0f, 1e-3f) << degrees;
    EXPECT_NEAR(inner_lip_opening(face), 0.2f, 1e-4f) << degrees;
  }
}

TEST(FaceMeasures, ClosedLipsMeasureZero) {
  std::vector<float> face = planted_face(0.0);
  const int pairs[3][2] = {{61, 67}, {62, 66}, {63, 65}};
  for (const auto& pair : pairs) face[size_t(2 * pair[1] + 1)] = face[size_t(2 * pair[0] + 1)];
  EXPECT_NEAR(inner_lip_opening(face), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace likeness::capture
