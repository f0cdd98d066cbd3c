// Playback through SDL2's "disk" driver (no sound card in CI): what reaches the device is the
// audio given, and the playback clock runs at real speed, behind what was handed over.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "kiosk/media/audio_player.h"

namespace likeness::media {
namespace {

namespace fs = std::filesystem;

TEST(AudioPlayer, DiskDriverReceivesTheSamplesAndTheClockFollowsRealTime) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "audio_player";
  fs::create_directories(dir);
  const fs::path raw = dir / "played.raw";
  fs::remove(raw);
  ::setenv("SDL_AUDIODRIVER", "disk", 1);
  ::setenv("SDL_DISKAUDIOFILE", raw.c_str(), 1);

  const int rate = 16000;
  std::vector<int16_t> samples(size_t(rate) * 6 / 10);  // 0.6 s
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = int16_t((i * 37) % 20000 - 10000);
  std::vector<double> clock_readings, wall_readings;
  {
    AudioPlayer player(samples, rate);
    EXPECT_DOUBLE_EQ(player.seconds(), 0.0);  // not started
    const auto start = std::chrono::steady_clock::now();
    player.start();
    while (!player.finished()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      clock_readings.push_back(player.seconds());
      wall_readings.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      ASSERT_LT(wall_readings.back(), 10.0) << "playback never finished";
    }
  }
  // The clock never runs backwards and keeps near the wall clock (the disk driver paces itself
  // by the buffer length; a loaded machine delays it, so the bound is loose but real).
  for (size_t i = 1; i < clock_readings.size(); ++i) EXPECT_GE(clock_readings[i] + 1e-9, clock_readings[i - 1]);
  ASSERT_GE(clock_readings.size(), 5u);
  EXPECT_GT(clock_readings.back(), 0.3);
  EXPECT_LE(clock_readings.back(), 0.6 + 0.1);  // the audio, then at most a device buffer of silence
  EXPECT_LT(clock_readings.back(), wall_readings.back() + 0.05);

  // What the device got holds exactly the samples given, after the silence SDL writes while
  // the device is still paused (how much depends on scheduling) and before the closing padding.
  std::ifstream in(raw, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<int16_t> played(bytes.size() / 2);
  std::memcpy(played.data(), bytes.data(), played.size() * 2);
  const auto first = std::find_if(played.begin(), played.end(), [](int16_t v) { return v != 0; });
  ASSERT_GE(played.end() - first, std::ptrdiff_t(samples.size()));
  EXPECT_TRUE(std::equal(samples.begin(), samples.end(), first));
}

TEST(AudioPlayer, BadRateIsAClearError) {
  EXPECT_THROW(AudioPlayer(std::vector<int16_t>(100), 1000), Error);
}

TEST(WallClock, RunsFromStart) {
  auto clock = make_wall_clock();
  clock->start();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_GE(clock->seconds(), 0.029);
  EXPECT_LT(clock->seconds(), 5.0);
}

}  // namespace
}  // namespace likeness::media
