// The lens model (calib/geometry.h): Brown-Conrady distortion in OpenCV's form. Device::project
// and Device::ray_direction invert each other to 1e-6 px over the whole image for a strong barrel
// and a strong pincushion lens, agree with cv::projectPoints to 1e-9 px, a folding lens is refused
// with the reason, and the calibration file keeps the distortion (older all-zero files still load).
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "avatar/common/error.h"
#include "calib/calibration_file.h"
#include "calib/geometry.h"
#include "calib/sim_rig.h"
#include "tests/support/expect_error.h"

namespace likeness::calib {
namespace {

// A wide 640x400 lens (f = 500 px: 44 degrees vertically), off-centre principal point.
Device wide_device(const std::array<double, 5>& k) {
  Device d;
  d.intrinsics = {640, 400, 500, 502, 327.5, 191.0};
  d.intrinsics.distortion = k;
  d.pose = Pose::look_at(Vec3(80, -40, 700), Vec3(0, 5, -40), Vec3::UnitY());
  return d;
}

const std::array<double, 5> kBarrel{-0.30, 0.09, 0.0012, -0.0008, -0.01};
const std::array<double, 5> kPincushion{0.25, 0.06, -0.0010, 0.0015, 0.0};

void expect_round_trip(const std::array<double, 5>& k, double min_border_px) {
  const Device d = wide_device(k);
  ASSERT_EQ(check_distortion(d.intrinsics), "");
  // A strong lens, or the test would not mean much.
  EXPECT_GT(d.intrinsics.max_border_displacement_px(), min_border_px);
  double worst = 0;
  const Vec3 centre = d.pose.centre();
  // Every 2nd pixel of the whole image, its edges included: pixel -> ray -> a point on it -> pixel.
  for (double y = -0.5; y <= d.intrinsics.height - 0.5; y += 2.0)
    for (double x = -0.5; x <= d.intrinsics.width - 0.5; x += 2.0) {
      const Vec2 px(x, y);
      const Vec3 X = centre + 650.0 * d.ray_direction(px);
      Vec2 back;
      ASSERT_TRUE(d.project(X, back)) << x << ", " << y;
      worst = std::max(worst, (back - px).norm());
    }
  EXPECT_LT(worst, 1e-6) << "worst round trip " << worst << " px";
  std::printf("round trip worst %.2e px; border displacement %.1f px\n", worst, d.intrinsics.max_border_displacement_px());
}

TEST(LensDistortion, BarrelRoundTripsOverTheWholeImage) { expect_round_trip(kBarrel, 20.0); }
TEST(LensDistortion, PincushionRoundTripsOverTheWholeImage) { expect_round_trip(kPincushion, 20.0); }

TEST(LensDistortion, AgreesWithOpenCvProjectPoints) {
  for (const auto& k : {kBarrel, kPincushion}) {
    const Device d = wide_device(k);
    std::vector<cv::Point3d> obj;
    std::vector<Vec2> ours;
    for (double y = -0.5; y <= 399.5; y += 20)
      for (double x = -0.5; x <= 639.5; x += 20) {
        const Vec3 X = d.pose.centre() + (600.0 + x) * d.ray_direction(Vec2(x, y));
        obj.emplace_back(X.x(), X.y(), X.z());
        Vec2 p;
        ASSERT_TRUE(d.project(X, p));
        ours.push_back(p);
      }
    cv::Matx33d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = d.pose.rotation(i, j);
    cv::Mat rvec;
    cv::Rodrigues(R, rvec);
    const cv::Vec3d tvec(d.pose.translation.x(), d.pose.translation.y(), d.pose.translation.z());
    const cv::Matx33d K(d.intrinsics.fx, 0, d.intrinsics.cx, 0, d.intrinsics.fy, d.intrinsics.cy, 0, 0, 1);
    const cv::Matx<double, 5, 1> dist(k[0], k[1], k[2], k[3], k[4]);
    std::vector<cv::Point2d> theirs;
    cv::projectPoints(obj, rvec, tvec, K, dist, theirs);
    double worst = 0;
    for (size_t i = 0; i < obj.size(); ++i) worst = std::max(worst, std::hypot(theirs[i].x - ours[i].x(), theirs[i].y - ours[i].y()));
    EXPECT_LT(worst, 1e-9);
    // A negative control: the pinhole of the same lens is far from OpenCV's distorted projection.
    Device pin = d;
    pin.intrinsics.distortion = {};
    Vec2 p;
    ASSERT_TRUE(pin.project(Vec3(obj[0].x, obj[0].y, obj[0].z), p));
    EXPECT_GT(std::hypot(theirs[0].x - p.x(), theirs[0].y - p.y()), 5.0);
  }
}

TEST(LensDistortion, APinholeIsUnchanged) {
  const Device d = wide_device({});
  EXPECT_FALSE(d.intrinsics.distorted());
  EXPECT_EQ(check_distortion(d.intrinsics), "");
  Vec2 p;
  const Vec3 X(12, -7, -30);
  ASSERT_TRUE(d.project(X, p));
  const Vec3 c = d.pose.to_device(X);
  EXPECT_NEAR(p.x(), d.intrinsics.fx * c.x() / c.z() + d.intrinsics.cx, 1e-12);
  EXPECT_NEAR(p.y(), d.intrinsics.fy * c.y() / c.z() + d.intrinsics.cy, 1e-12);
}

TEST(LensDistortion, AFoldingLensIsRefusedWithTheReason) {
  // Barrel so strong that r (1 + k1 r^2) turns back at r = 1/sqrt(3 |k1|) = 0.58, inside the
  // image's corner radius 0.77 at this focal length.
  Device d = wide_device({-1.0, 0, 0, 0, 0});
  const std::string why = check_distortion(d.intrinsics);
  EXPECT_NE(why.find("folds"), std::string::npos) << why;
  d.intrinsics.distortion = {0.1, std::nan(""), 0, 0, 0};
  EXPECT_NE(check_distortion(d.intrinsics).find("finite"), std::string::npos);
  // Tangential terms that fold the image.
  d.intrinsics.distortion = {0, 0, 0.9, 0, 0};
  EXPECT_NE(check_distortion(d.intrinsics).find("folds"), std::string::npos);
  // A ray beyond a lens's one-to-one field is not projected (the polynomial would fold it back in).
  d.intrinsics.distortion = {-1.0, 0, 0, 0, 0};
  Vec2 p;
  EXPECT_FALSE(d.project(d.pose.centre() + d.pose.rotation.transpose() * Vec3(0.9, 0, 1), p));
  EXPECT_TRUE(d.project(d.pose.centre() + d.pose.rotation.transpose() * Vec3(0.3, 0, 1), p));
}

// A barrel lens with k1 < 0 < k2 (9 k1^2 > 20 k2): r (1 + k1 r^2 + k2 r^4) turns back between
// r = 1.95 and 5.12 and grows again beyond, through 0 at r = 6.0 (a ray 80 degrees off axis would
// land next to the principal point). The image is well inside the first fold (corner radius 0.78
// here), so the lens is accepted, and rays past the fold must not be projected, also where the
// polynomial grows again.
TEST(LensDistortion, RaysBeyondTheFirstFoldAreNotSeenWhereThePolynomialGrowsAgain) {
  const Device d = wide_device({-0.1, 0.002, 0, 0, 0});
  EXPECT_EQ(check_distortion(d.intrinsics), "");
  const auto ray = [&](double r) -> Vec3 { return d.pose.centre() + d.pose.rotation.transpose() * Vec3(r, 0, 1); };
  Vec2 p;
  EXPECT_TRUE(d.project(ray(0.5), p));
  EXPECT_TRUE(d.project(ray(1.8), p)) << "before the fold";
  EXPECT_FALSE(d.project(ray(3.0), p)) << "inside the fold";
  EXPECT_FALSE(d.project(ray(6.0), p)) << "growing again, the radial map near 0: it would land in the image";
  EXPECT_FALSE(d.project(ray(7.0), p)) << "growing again, still beyond the first fold";
  // The same with k3 (the cubic's critical points in closed form).
  const Device cubic = wide_device({-0.1, 0.002, 0, 0, 1e-6});
  EXPECT_EQ(check_distortion(cubic.intrinsics), "");
  EXPECT_TRUE(cubic.project(ray(1.8), p));
  EXPECT_FALSE(cubic.project(ray(7.0), p));
}

TEST(LensDistortion, TheSimulatedLensOptionIsParsedStrictly) {
  EXPECT_EQ(parse_distortion("barrel"), (std::array<double, 5>{-0.45, 0.15, 0, 0, 0}));
  EXPECT_EQ(parse_distortion("-0.1,0.02,0,0.001"), (std::array<double, 5>{-0.1, 0.02, 0, 0.001, 0}));
  EXPECT_EQ(parse_distortion("-0.1,0.02,0,0,0.003")[4], 0.003);
  for (const char* bad : {"", "0.1,0,0,0,", "0.1,,0,0", "0.1,0,0", "0.1,0,0,0,0,0", "0.1,x,0,0", "nan,0,0,0"})
    EXPECT_THROW(parse_distortion(bad), Error) << bad;
}

Calibration distorted_calibration() {
  Calibration c;
  c.projector_name = "wide";
  c.projector = wide_device(kBarrel);
  c.surface_hash = "0123456789abcdef";
  c.surface_source = "test";
  c.block_size = Vec3(100, 120, 60);
  c.stats = {"simulated", 0.1, 0, 0, 0.9, "good", {}};
  return c;
}

TEST(LensDistortion, TheCalibrationFileKeepsIt) {
  const Calibration c = distorted_calibration();
  const std::string text = format_calibration(c);
  const Calibration d = parse_calibration(text, "mem");
  for (size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(d.projector.intrinsics.distortion[i], kBarrel[i]);
  // A file written before distortion was modelled held zeros: it still loads, as a pinhole.
  Calibration old = c;
  old.projector.intrinsics.distortion = {};
  EXPECT_FALSE(parse_calibration(format_calibration(old), "old.json").projector.intrinsics.distorted());
  // A folding lens in a file is refused naming the field.
  Calibration bent = c;
  bent.projector.intrinsics.distortion = {-1.0, 0, 0, 0, 0};
  EXPECT_ERROR_CONTAINS(parse_calibration(format_calibration(bent), "bent.json"),
                        "bent.json: field 'projector.distortion'", "folds")
      << "a folding lens was accepted";
}

}  // namespace
}  // namespace likeness::calib
