// Gap filling and the drop rule on planted tracks whose points move linearly, so an
// interpolated frame must equal the planted one.
#include <gtest/gtest.h>

#include "avatar/capture/face_tracker.h"
#include "planted_tracks.h"

namespace likeness::capture {
namespace {

using test::lose;
using test::planted_track;

TEST(InterpolateShortGaps, FillsShortInnerGapsExactly) {
  const ClipTrack truth = planted_track(20);
  ClipTrack track = truth;
  lose(track, 3, 1);
  lose(track, 8, 3);
  EXPECT_EQ(interpolate_short_gaps(track, 3), 4);
  for (int f = 0; f < 20; ++f) {
    const bool filled = f == 3 || (f >= 8 && f <= 10);
    EXPECT_EQ(track.status[size_t(f)], filled ? FrameStatus::kInterpolated : FrameStatus::kTracked) << f;
    for (size_t k = 0; k < truth.frame(f).size(); ++k)
      ASSERT_NEAR(track.frame(f)[k], truth.frame(f)[k], 1e-4f) << "frame " << f << " value " << k;
  }
}

TEST(InterpolateShortGaps, LeavesLongGapsAndClipEndsLost) {
  ClipTrack track = planted_track(20);
  lose(track, 0, 2);    // start of the clip: nothing before it
  lose(track, 6, 4);    // longer than max_gap
  lose(track, 18, 2);   // end of the clip
  EXPECT_EQ(interpolate_short_gaps(track, 3), 0);
  EXPECT_EQ(track.count(FrameStatus::kLost), 8);
  EXPECT_EQ(track.frame(7)[0], 0.0f);
  EXPECT_EQ(interpolate_short_gaps(track, 4), 4) << "with max_gap 4 the inner gap is filled";
  EXPECT_EQ(track.count(FrameStatus::kLost), 4);
}

TEST(InterpolateShortGaps, ZeroMaxGapFillsNothing) {
  ClipTrack track = planted_track(10);
  lose(track, 4, 1);
  EXPECT_EQ(interpolate_short_gaps(track, 0), 0);
}

TEST(DropReason, TenPercentOfSeventyFiveFrames) {
  ClipTrack track = planted_track(75);
  lose(track, 10, 3);
  lose(track, 30, 3);
  lose(track, 50, 1);
  interpolate_short_gaps(track, 3);
  EXPECT_EQ(drop_reason(track, 0.10), std::nullopt) << "7 misses of 75 (9.3%) pass";
  lose(track, 60, 1);
  interpolate_short_gaps(track, 3);
  const auto why = drop_reason(track, 0.10);
  ASSERT_TRUE(why.has_value()) << "8 misses of 75 (10.7%) drop, although all were filled";
  EXPECT_NE(why->find("tracking lost on 8 of 75 frames (0 still lost, 8 interpolated)"),
            std::string::npos) << *why;
}

TEST(Classify, TrackedDroppedAndFaceless) {
  ClipResult result;
  result.track = planted_track(75);
  lose(result.track, 0, 5);
  classify(result, 0.10);
  EXPECT_EQ(result.outcome, ClipOutcome::kTracked);
  EXPECT_EQ(result.frames_lost, 5);
  lose(result.track, 40, 10);
  classify(result, 0.10);
  EXPECT_EQ(result.outcome, ClipOutcome::kDropped);
  EXPECT_EQ(result.track.frame_count(), 75) << "a dropped clip keeps its track";
  lose(result.track, 0, 75);
  classify(result, 0.10);
  EXPECT_EQ(result.outcome, ClipOutcome::kFailed);
  EXPECT_NE(result.reason.find("no face in any of 75 frames"), std::string::npos) << result.reason;
  EXPECT_EQ(result.track.frame_count(), 0);
}

}  // namespace
}  // namespace likeness::capture
