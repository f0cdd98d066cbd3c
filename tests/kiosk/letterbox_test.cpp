// fit_inside from planted cases: the fitted rectangle keeps the aspect ratio, stays inside the
// target, touches two opposite edges and is centred.
#include <cstdlib>

#include <gtest/gtest.h>

#include "kiosk/window/letterbox.h"

namespace likeness::window {
namespace {

TEST(Letterbox, SameShapeCoversExactly) {
  const FitRect r = fit_inside({640, 480}, {1280, 960});
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.x1, 1280);
  EXPECT_EQ(r.y1, 960);
  EXPECT_TRUE(covers(r, {1280, 960}));
  EXPECT_TRUE(covers(fit_inside({640, 480}, {640, 480}), {640, 480}));
}

TEST(Letterbox, WiderTargetGetsSideBars) {
  const FitRect r = fit_inside({640, 480}, {800, 400});  // 533.3 wide
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.y1, 400);
  EXPECT_EQ(r.x1 - r.x0, 533);
  EXPECT_EQ(r.x0, 133);
  EXPECT_FALSE(covers(r, {800, 400}));
}

TEST(Letterbox, TallerTargetGetsBarsAboveAndBelow) {
  const FitRect r = fit_inside({1024, 1024}, {720, 1280});  // a portrait kiosk screen
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.x1, 720);
  EXPECT_EQ(r.y0, 280);
  EXPECT_EQ(r.y1, 1000);
}

TEST(Letterbox, EveryShapeStaysInsideAndKeepsItsAspect) {
  for (uint32_t sw : {1u, 3u, 640u, 1023u, 4096u})
    for (uint32_t sh : {1u, 7u, 480u, 1024u})
      for (uint32_t tw : {1u, 2u, 333u, 1920u})
        for (uint32_t th : {1u, 5u, 1080u, 4000u}) {
          const FitRect r = fit_inside({sw, sh}, {tw, th});
          SCOPED_TRACE(testing::Message() << sw << "x" << sh << " into " << tw << "x" << th);
          ASSERT_GE(r.x0, 0);
          ASSERT_GE(r.y0, 0);
          ASSERT_LE(r.x1, int32_t(tw));
          ASSERT_LE(r.y1, int32_t(th));
          ASSERT_GT(r.x1, r.x0);
          ASSERT_GT(r.y1, r.y0);
          const bool full_width = r.x0 == 0 && r.x1 == int32_t(tw);
          const bool full_height = r.y0 == 0 && r.y1 == int32_t(th);
          ASSERT_TRUE(full_width || full_height);
          // Centred to within a pixel.
          ASSERT_LE(std::abs(r.x0 - (int32_t(tw) - r.x1)), 1);
          ASSERT_LE(std::abs(r.y0 - (int32_t(th) - r.y1)), 1);
          // Aspect kept to within the rounding of the fitted side (which is at least 1 pixel).
          const double w = r.x1 - r.x0, h = r.y1 - r.y0;
          if (full_width && !full_height && h > 1) {
            ASSERT_NEAR(h, w * sh / sw, 0.5 + 1e-9);
          } else if (full_height && !full_width && w > 1) {
            ASSERT_NEAR(w, h * sw / sh, 0.5 + 1e-9);
          }
        }
}

}  // namespace
}  // namespace likeness::window
