// The tracking-lost rule on planted videos made from a shared clip: black and blank frames must
// be lost (then interpolated), a face that jumps must be found again where it went, and a video
// without a face must fail with a reason.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "avatar/capture/face_tracker.h"
#include "grid_data.h"

namespace likeness::capture {
namespace {

namespace fs = std::filesystem;
using test::fresh_output_dir;
using test::grid_video;

class PlantedVideo : public test::GridDataTest {
 protected:
  // Rewrites clip bbaf2n as Motion-JPEG with `edit(frame_index, frame)` applied to each frame.
  template <typename Edit>
  fs::path write_video(const std::string& name, Edit edit, int max_frames = 75) {
    const fs::path path = fresh_output_dir("planted_video_" + name) / (name + ".avi");
    cv::VideoCapture in(grid_video("bbaf2n").string(), cv::CAP_FFMPEG);
    EXPECT_TRUE(in.isOpened());
    cv::VideoWriter out(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                        25.0, cv::Size(360, 288));
    EXPECT_TRUE(out.isOpened()) << "OpenCV cannot write Motion-JPEG through FFmpeg";
    cv::Mat frame;
    for (int i = 0; i < max_frames && in.read(frame); ++i) {
      edit(i, frame);
      out.write(frame);
    }
    return path;
  }

  FaceTracker tracker_{ShapeModel::load()};
};

TEST_F(PlantedVideo, BlackAndBlankFramesAreLostThenFilled) {
  // 30 is a periodic detection frame, 35 and 46 are followed from the previous frame.
  const fs::path video = write_video("blank", [](int i, cv::Mat& frame) {
    if (i == 30 || i == 31 || i == 35) frame.setTo(0);
    if (i == 46) frame.setTo(128);
  });
  const ClipResult r = tracker_.track_video(video, "blank");
  ASSERT_EQ(r.outcome, ClipOutcome::kTracked) << r.reason;
  ASSERT_EQ(r.track.frame_count(), 75);
  for (int f = 0; f < 75; ++f) {
    const bool planted = f == 30 || f == 31 || f == 35 || f == 46;
    EXPECT_EQ(r.track.status[size_t(f)], planted ? FrameStatus::kInterpolated : FrameStatus::kTracked)
        << "frame " << f;
  }
  EXPECT_EQ(r.frames_interpolated, 4);
}

TEST_F(PlantedVideo, AFaceThatJumpsIsFoundWhereItWent) {
  constexpr int kShift = 100;  // pixels to the right, frames 55 and 56
  const fs::path video = write_video("jump", [](int i, cv::Mat& frame) {
    if (i != 55 && i != 56) return;
    cv::Mat moved = cv::Mat::zeros(frame.size(), frame.type());
    frame(cv::Rect(0, 0, 360 - kShift, 288)).copyTo(moved(cv::Rect(kShift, 0, 360 - kShift, 288)));
    frame = moved;
  });
  const ClipResult r = tracker_.track_video(video, "jump");
  ASSERT_EQ(r.outcome, ClipOutcome::kTracked) << r.reason;
  for (const int f : {55, 56}) {
    ASSERT_EQ(r.track.status[size_t(f)], FrameStatus::kTracked) << f;
    // Point 30, the nose tip, follows the face.
    EXPECT_NEAR(r.track.frame(f)[60] - r.track.frame(54)[60], float(kShift), 6.0f) << f;
    EXPECT_NEAR(r.track.frame(57)[60] - r.track.frame(54)[60], 0.0f, 6.0f) << "and back";
  }
}

TEST_F(PlantedVideo, NoFaceAtAllIsAFailureWithAReason) {
  const fs::path video = write_video("faceless", [](int, cv::Mat& frame) { frame.setTo(40); }, 12);
  const ClipResult r = tracker_.track_video(video, "faceless");
  EXPECT_EQ(r.outcome, ClipOutcome::kFailed);
  EXPECT_NE(r.reason.find("no face in any of 12 frames"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find(video.string()), std::string::npos) << r.reason;
  EXPECT_EQ(r.track.frame_count(), 0);
  EXPECT_EQ(r.detector_runs, 12) << "with no face the detector runs on every frame";
}

TEST_F(PlantedVideo, TooManyLostFramesDropTheClip) {
  const fs::path video = write_video("dark", [](int i, cv::Mat& frame) {
    if (i >= 20 && i < 30) frame.setTo(0);  // 10 of 75 frames, more than 10%
  });
  const ClipResult r = tracker_.track_video(video, "dark");
  EXPECT_EQ(r.outcome, ClipOutcome::kDropped);
  EXPECT_EQ(r.frames_lost, 10) << "a run longer than max_gap stays lost";
  EXPECT_NE(r.reason.find("tracking lost on 10 of 75 frames"), std::string::npos) << r.reason;
  EXPECT_EQ(r.track.frame_count(), 75) << "a dropped clip keeps its track";
}

}  // namespace
}  // namespace likeness::capture
