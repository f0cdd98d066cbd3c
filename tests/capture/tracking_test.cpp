// Tracking three shared GRID clips: complete, plausible tracks, and lips that close at the onsets
// of words starting with b or p (bin, blue, by, place, please), as the alignment times them.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "avatar/capture/dataset_tracker.h"
#include "avatar/capture/face_measures.h"
#include "avatar/capture/grid_corpus.h"
#include "grid_data.h"

namespace likeness::capture {
namespace {

using test::grid_align;
using test::grid_job;

// "place blue by c six please", "place red by j six please", "bin red at s eight please":
// 4, 3 and 2 bilabial onsets.
const std::vector<std::string> kClips = {"pbbc6p", "prbj6p", "bras8p"};
constexpr int kWidth = 360;
constexpr int kHeight = 288;

class SharedClips : public test::GridDataTest {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::is_directory(test::grid_dir())) return;  // SetUp() fails each test
    std::vector<ClipJob> jobs;
    for (const std::string& id : kClips) jobs.push_back(grid_job(id));
    DatasetOptions options;
    options.threads = 2;
    result_ = new DatasetResult(track_clips(jobs, options));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static DatasetResult* result_;
};
DatasetResult* SharedClips::result_ = nullptr;

TEST_F(SharedClips, EveryFrameHas68PointsOnTheFace) {
  ASSERT_NE(result_, nullptr);
  ASSERT_EQ(result_->clips.size(), kClips.size());
  EXPECT_EQ(result_->summary.tracked, kClips.size()) << format_summary(result_->summary);
  for (size_t c = 0; c < kClips.size(); ++c) {
    const ClipResult& clip = result_->clips[c];
    SCOPED_TRACE(clip.clip_id);
    EXPECT_EQ(clip.clip_id, kClips[c]) << "results keep the order of the jobs";
    ASSERT_EQ(clip.outcome, ClipOutcome::kTracked) << clip.reason;
    ASSERT_EQ(clip.track.frame_count(), 75);
    EXPECT_EQ(clip.track.points_xy.size(), size_t(75 * 2 * kPointCount));
    EXPECT_FLOAT_EQ(clip.track.fps, 25.0f);
    EXPECT_EQ(clip.frames_lost, 0);
    EXPECT_LE(clip.frames_interpolated, 3);
    EXPECT_GE(clip.detector_runs, 8) << "frames 0, 10, ..., 70 at least";
    bool sub_pixel = false;
    for (int f = 0; f < 75; ++f) {
      SCOPED_TRACE("frame " + std::to_string(f));
      const std::span<const float> xy = clip.track.frame(f);
      for (int p = 0; p < kPointCount; ++p) {
        const float x = xy[size_t(2 * p)];
        const float y = xy[size_t(2 * p + 1)];
        ASSERT_TRUE(std::isfinite(x) && std::isfinite(y));
        ASSERT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight) << "point " << p;
        sub_pixel = sub_pixel || x != std::round(x);
      }
      // The face: about 45 px between the eyes here, a face box of plausible size, and the iBUG
      // layout the right way up (eyes above nose tip above mouth above chin; subject's right
      // eye on the image's left).
      const float iod = inter_ocular_distance(xy);
      EXPECT_GT(iod, 35.0f);
      EXPECT_LT(iod, 60.0f);
      float left = 1e9f, right = -1e9f, top = 1e9f, bottom = -1e9f;
      for (int p = 0; p < kPointCount; ++p) {
        left = std::min(left, xy[size_t(2 * p)]);
        right = std::max(right, xy[size_t(2 * p)]);
        top = std::min(top, xy[size_t(2 * p + 1)]);
        bottom = std::max(bottom, xy[size_t(2 * p + 1)]);
      }
      EXPECT_GT(right - left, 1.5f * iod);
      EXPECT_LT(right - left, 3.5f * iod);
      EXPECT_GT(bottom - top, 1.5f * iod);
      EXPECT_LT(bottom - top, 3.5f * iod);
      const float eyes_y = 0.5f * (right_eye_centre(xy).y + left_eye_centre(xy).y);
      EXPECT_LT(right_eye_centre(xy).x, left_eye_centre(xy).x);
      EXPECT_LT(eyes_y, xy[2 * 33 + 1]);          // base of the nose
      EXPECT_LT(xy[2 * 33 + 1], xy[2 * 51 + 1]);  // upper lip
      EXPECT_LT(xy[2 * 57 + 1], xy[2 * 8 + 1]);   // lower lip above chin
    }
    EXPECT_TRUE(sub_pixel) << "points must keep the predictor's sub-pixel positions";
  }
}

// The inner-lip opening (IOD units) of every frame.
std::vector<float> openings(const ClipTrack& track) {
  std::vector<float> out;
  for (int f = 0; f < track.frame_count(); ++f) out.push_back(inner_lip_opening(track.frame(f)));
  return out;
}

float speech_median(const std::vector<float>& open, const std::vector<AlignedWord>& words) {
  std::vector<float> speech;
  for (const AlignedWord& w : words) {
    if (w.is_silence()) continue;
    for (int f = align_units_to_frame(w.start, 25.0); f < align_units_to_frame(w.end, 25.0); ++f)
      speech.push_back(open[size_t(f)]);
  }
  std::sort(speech.begin(), speech.end());
  return speech[speech.size() / 2];
}

constexpr int kWindow = 4;  // frames: the onset frame and the next three

float window_minimum(const std::vector<float>& open, int first) {
  float lowest = 1e9f;
  for (int f = first; f < first + kWindow && f < int(open.size()); ++f) lowest = std::min(lowest, open[size_t(f)]);
  return lowest;
}

// The smallest opening in the window at each bilabial word's onset.
std::vector<float> onset_minima(const std::vector<float>& open, const std::vector<AlignedWord>& words) {
  static const std::set<std::string> kBilabial = {"bin", "blue", "by", "place", "please"};
  std::vector<float> minima;
  for (const AlignedWord& w : words)
    if (kBilabial.count(w.word)) minima.push_back(window_minimum(open, align_units_to_frame(w.start, 25.0)));
  return minima;
}

// The same for a window starting at every frame of speech.
std::vector<float> window_minima_in_speech(const std::vector<float>& open,
                                           const std::vector<AlignedWord>& words) {
  std::vector<float> minima;
  for (const AlignedWord& w : words) {
    if (w.is_silence()) continue;
    for (int f = align_units_to_frame(w.start, 25.0); f < align_units_to_frame(w.end, 25.0); ++f)
      minima.push_back(window_minimum(open, f));
  }
  return minima;
}

float mean(const std::vector<float>& v) {
  float sum = 0;
  for (const float x : v) sum += x;
  return sum / float(v.size());
}

// Measured on 43 GRID s1 clips with such words: every onset minimum was below its clip's speech
// median (worst 0.92 of it), their clip mean 0.32..0.82 of it. The three clips here have clear
// contrasts (0.33, 0.32, 0.44), and lower onset minima than 4-frame windows anywhere in the
// speech (0.61, 0.62, 0.68), which is the negative control: most windows hold no closure.
TEST_F(SharedClips, LipsCloseAtBilabialWordOnsets) {
  ASSERT_NE(result_, nullptr);
  for (const ClipResult& clip : result_->clips) {
    SCOPED_TRACE(clip.clip_id);
    ASSERT_EQ(clip.outcome, ClipOutcome::kTracked) << clip.reason;
    const std::vector<AlignedWord> words = load_align(grid_align(clip.clip_id));
    const std::vector<float> open = openings(clip.track);
    const float median = speech_median(open, words);
    EXPECT_GT(median, 0.05f) << "the mouth opens during speech";
    const std::vector<float> minima = onset_minima(open, words);
    ASSERT_GE(minima.size(), 2u);
    for (size_t i = 0; i < minima.size(); ++i)
      EXPECT_LT(minima[i], 0.9f * median) << "onset " << i << ": " << minima[i] << " vs median " << median;
    EXPECT_LT(mean(minima), 0.6f * median) << "mean onset minimum " << mean(minima) << " vs median " << median;

    const float anywhere = mean(window_minima_in_speech(open, words));
    EXPECT_LT(mean(minima), anywhere - 0.15f * median)
        << "onsets " << mean(minima) << ", any window " << anywhere << ", median " << median;
  }
}

}  // namespace
}  // namespace likeness::capture
