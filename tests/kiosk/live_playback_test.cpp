// Live playback on Xvfb with SDL's disk audio driver: the audio clock drives which motion-track
// frame is shown, the whole utterance is shown in order, and the player stops after it.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "avatar/motion/basis_file.h"
#include "kiosk/app/prototype_avatar.h"
#include "kiosk/playback/live_playback.h"

namespace likeness::playback {
namespace {

TEST(LivePlayback, TrackFrameFollowsTheClock) {
  EXPECT_EQ(track_frame_at(0.0, 25.0, 50), 0);
  EXPECT_EQ(track_frame_at(0.039, 25.0, 50), 0);
  EXPECT_EQ(track_frame_at(0.041, 25.0, 50), 1);
  EXPECT_EQ(track_frame_at(1.0, 30.0, 100), 30);
  EXPECT_EQ(track_frame_at(-0.5, 25.0, 50), 0);   // before the start: the first frame
  EXPECT_EQ(track_frame_at(10.0, 25.0, 50), 49);  // after the end: the last (rest) frame
  EXPECT_EQ(track_frame_at(1.0, 25.0, 0), 0);
}

TEST(LivePlayback, PlaysAShortUtteranceInAWindowWithSound) {
  const std::filesystem::path raw = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "live_playback.raw";
  std::filesystem::create_directories(raw.parent_path());
  ::setenv("SDL_AUDIODRIVER", "disk", 1);
  ::setenv("SDL_DISKAUDIOFILE", raw.c_str(), 1);

  const motion::Basis basis =
      motion::load_basis(std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  const app::AvatarAssets assets = app::make_prototype_avatar(basis, make_uv_checker(256, 8), {});
  // 1.2 s at 25 fps: the jaw opens and closes twice.
  synth::MotionTrack track;
  track.fps = 25.0;
  track.alphas = Eigen::MatrixXd::Zero(30, basis.mode_count);
  for (int f = 0; f < 30; ++f) track.alphas(f, 0) = 0.5 * std::sin(f * M_PI / 15.0) * std::sin(f * M_PI / 15.0);
  track.blink.assign(30, 0.0);
  track.gaze.assign(30, {});
  track.timing.duration = 1.2;
  audio::Audio audio{std::vector<int16_t>(size_t(1.2 * 16000), 0), 16000};
  for (size_t i = 0; i < audio.samples.size(); ++i) audio.samples[i] = int16_t(1000 * std::sin(double(i) * 0.1));

  PlaybackOptions options;
  options.window.width = 320;
  options.window.height = 240;
  options.view.width = 320;
  options.view.height = 240;
  options.view.samples = 1;
  options.tail_seconds = 0.2;
  const PlaybackReport report = play_in_window(assets, track, audio, options);
  EXPECT_TRUE(report.audio_clock);
  EXPECT_GE(report.seconds, 1.2 + 0.2);  // played to the end of the speech and its tail
  EXPECT_LT(report.seconds, 5.0);        // and then stopped
  EXPECT_GE(report.frames_presented, report.track_frames_shown);
  // A loaded 2-core machine may skip track frames (the clock wins over the frame loop), but
  // most of the utterance must have been on screen.
  EXPECT_GE(report.track_frames_shown, 15) << report.frames_presented << " window frames";
}

}  // namespace
}  // namespace likeness::playback
