// `likeness say` end to end, as a user runs it: build the bundled photo's avatar, say a sentence
// full of lip closures, then read the MP4 back like a player and check what the issue asks:
// the frame count and the audio length match the speech, and the mouth region of the video
// follows the synthesized lip aperture (Pearson r, and the lag of the best cross-correlation
// within one frame), with a negative control that a misaligned aperture does not fit as well.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

extern "C" {
#include <libavformat/avformat.h>
}

#include "avatar/synth/motion_track.h"
#include "avatar/train/lip_aperture.h"
#include "avatar/train/model_dir.h"
#include "avatar/train/model_files.h"

namespace likeness {
namespace {

namespace fs = std::filesystem;

const fs::path kOut = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "say_sync";

::testing::AssertionResult run(const std::string& command) {
  if (std::system((command + " > " + (kOut / "log.txt").string() + " 2>&1").c_str()) == 0)
    return ::testing::AssertionSuccess();
  std::ifstream log(kOut / "log.txt");
  return ::testing::AssertionFailure() << command << "\n" << std::string(std::istreambuf_iterator<char>(log), {});
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) * (a[i] - ma);
    bb += (b[i] - mb) * (b[i] - mb);
  }
  return ab / std::sqrt(aa * bb);
}

// r of a[i] against b[i + lag] over the frames both cover.
double lagged_pearson(const std::vector<double>& a, const std::vector<double>& b, int lag) {
  std::vector<double> x, y;
  for (int i = 0; i < int(a.size()); ++i)
    if (i + lag >= 0 && i + lag < int(b.size())) {
      x.push_back(a[size_t(i)]);
      y.push_back(b[size_t(i + lag)]);
    }
  return pearson(x, y);
}

struct Probe {
  int64_t video_frames = 0;
  double video_seconds = 0, audio_seconds = 0;
};

Probe probe(const fs::path& path) {
  AVFormatContext* in = nullptr;
  Probe p;
  if (avformat_open_input(&in, path.c_str(), nullptr, nullptr) != 0) return p;
  avformat_find_stream_info(in, nullptr);
  for (unsigned i = 0; i < in->nb_streams; ++i) {
    const AVStream* s = in->streams[i];
    const double seconds = double(s->duration) * av_q2d(s->time_base);
    if (s->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) {
      p.video_frames = s->nb_frames;
      p.video_seconds = seconds;
    } else if (s->codecpar->codec_type == AVMEDIA_TYPE_AUDIO) {
      p.audio_seconds = seconds;
    }
  }
  avformat_close_input(&in);
  return p;
}

TEST(Say, VideoAudioAndMouthAreInStep) {
  fs::remove_all(kOut);
  fs::create_directories(kOut);
  const std::string likeness = LIKENESS_BINARY;
  const fs::path avatar = kOut / "astronaut", video = kOut / "say.mp4", track_path = kOut / "say.motion";
  ASSERT_TRUE(run(likeness + " build -o " + avatar.string()));
  const int fps = 25;
  ASSERT_TRUE(run(likeness + " say --avatar " + avatar.string() +
                  " --text 'Bob and Pam made a map. My mom paid me a bomb.' --fps 25 --samples 1 -o " + video.string() +
                  " --track " + track_path.string()));

  const synth::MotionTrack track = synth::load_motion_track(track_path);
  const Probe p = probe(video);
  EXPECT_EQ(p.video_frames, track.frames());
  EXPECT_NEAR(p.video_seconds, double(track.frames()) / fps, 1e-6);
  // The speech's length within one frame (AAC's last 1024-sample frame rounds it up a little).
  EXPECT_NEAR(p.audio_seconds, track.timing.duration, 1.0 / fps + 1024.0 / 22050.0);
  EXPECT_NEAR(double(track.frames()) / fps, track.timing.duration, 1.0 / fps);

  // The mouth region in the video's pixels: between the mouth corners, from the upper inner lip
  // down to 40% of the way from the lower lip to the chin (room for the jaw to open).
  const nlohmann::json points = nlohmann::json::parse(std::ifstream(avatar / "points.json"))["points"];
  const auto px = [&](const char* name, int axis) { return points[name][size_t(axis)].get<double>(); };
  cv::VideoCapture capture(video.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  const double photo_h = nlohmann::json::parse(std::ifstream(avatar / "points.json"))["image"]["height"].get<double>();
  std::vector<double> darkness;
  for (cv::Mat frame; capture.read(frame);) {
    const double scale = frame.rows / photo_h;  // the photo fills the frame's height (contain, same shape)
    const double offset_x = 0.5 * (frame.cols - scale * photo_h);  // square photo, square frame: 0
    const double lower = px("lower_lip_middle", 1), chin = px("chin", 1);
    const cv::Rect box(int(offset_x + scale * px("mouth_right_corner", 0)), int(scale * px("mouth_inner_upper", 1)),
                       int(scale * (px("mouth_left_corner", 0) - px("mouth_right_corner", 0))),
                       int(scale * (lower + 0.4 * (chin - lower) - px("mouth_inner_upper", 1))));
    cv::Mat grey;
    cv::cvtColor(frame(box), grey, cv::COLOR_BGR2GRAY);
    darkness.push_back(-cv::mean(grey)[0]);
  }
  ASSERT_EQ(int(darkness.size()), track.frames());

  const train::ModelDir models{train::default_model_dir()};
  const train::LandmarkModel landmarks = train::load_landmark_model(models.landmarks());
  const std::vector<double> aperture = train::lip_aperture(landmarks, landmarks.reference, track.alphas);
  int best_lag = 0;
  double best = -2.0;
  for (int lag = -5; lag <= 5; ++lag)
    if (const double r = lagged_pearson(darkness, aperture, lag); r > best) {
      best = r;
      best_lag = lag;
    }
  const double r0 = pearson(darkness, aperture);
  std::cout << "mouth darkness vs synthesized aperture: r " << r0 << ", best lag " << best_lag << " frames (r " << best
            << "), r at a 6-frame shift " << lagged_pearson(darkness, aperture, 6) << "\n";
  EXPECT_GT(r0, 0.8);
  EXPECT_LE(std::abs(best_lag), 1);  // in sync within one frame
  // Negative control: the same aperture six frames (240 ms) late explains the video clearly worse.
  EXPECT_LT(lagged_pearson(darkness, aperture, 6), r0 - 0.2);
}

}  // namespace
}  // namespace likeness
