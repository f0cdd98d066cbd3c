// The rest stage (train/rest_stage.h) on planted clips: real alphas that are the planted HMM
// set's own synthesis plus a known function of the photograph, with garbage in the lost frames.
// The stage must recover the function, leave out what synthesis refuses and fit nothing from
// too few clips.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "avatar/synth/synthesize.h"
#include "avatar/train/rest_stage.h"
#include "tests/synth/planted_synth.h"

namespace likeness::train {
namespace {

constexpr int kModes = 2;

LandmarkModel two_mode_landmarks() {
  LandmarkModel lm;
  lm.reference = Eigen::Matrix2Xd::Random(2, 68);
  lm.modes = Eigen::MatrixXd::Zero(136, kModes);
  lm.modes(10, 0) = 1.0;  // point 5, x
  lm.modes(11, 1) = 1.0;  // point 5, y
  return lm;
}

Eigen::Matrix2d planted_map() {
  Eigen::Matrix2d m;
  m << -0.6, 0.2,  //
      0.1, -0.4;
  return m;
}
const Eigen::Vector2d kConstant(0.03, -0.02);

// Frames 0 and 1 lost (garbage alphas), the photograph at frame 2 with an expression of its own.
// The settling planted with `settle`: by the end of speech the offset has changed by settle * p.
std::vector<RestClip> planted_clips(const LandmarkModel& lm, int count, unsigned seed, double fps = 25.0,
                                    const Eigen::Matrix2d& settle = Eigen::Matrix2d::Zero()) {
  const speech::PhoneTiming timing = synth::testing::planted_timing();
  synth::SynthesisOptions at_rate;
  at_rate.fps = fps;
  const Eigen::MatrixXd synthesized = synth::synthesize_motion(synth::testing::planted_set(), timing, at_rate).alphas;
  std::mt19937 rng(seed);
  std::normal_distribution<double> photo(0.0, 0.2);
  std::vector<RestClip> clips;
  for (int i = 0; i < count; ++i) {
    RestClip c;
    c.id = "clip" + std::to_string(i);
    c.fps = fps;
    c.phones = timing;
    const Eigen::Vector2d p(photo(rng), photo(rng));
    c.photo_shape = lm.reference;
    c.photo_shape(0, 5) += p[0];
    c.photo_shape(1, 5) += p[1];
    const Eigen::Vector2d offset = planted_map() * p + kConstant;
    // alphas.txt measures from the clip's rest frames, not from the photograph: the real motion
    // from the photograph is alphas - alphas[photo], which the stage must take.
    const Eigen::RowVector2d photograph_alphas(0.3, -0.2);
    c.alphas = (synthesized.rowwise() + offset.transpose()).rowwise() + photograph_alphas;
    for (Eigen::Index f = 0; f < c.alphas.rows(); ++f)
      c.alphas.row(f) += settle_weight(timing, double(f) / fps) * (settle * p).transpose();
    c.usable.assign(size_t(synthesized.rows()), true);
    c.usable[0] = c.usable[1] = false;
    c.alphas.topRows(2).setConstant(1e3);
    c.photo_frame = 2;
    c.alphas.row(2) = photograph_alphas;
    clips.push_back(std::move(c));
  }
  return clips;
}

TEST(RestStage, RecoversThePlantedMapFromTheUsableFrames) {
  const LandmarkModel lm = two_mode_landmarks();
  std::vector<std::string> lines;
  const RestStageResult r =
      run_rest_stage(planted_clips(lm, 40, 1), synth::testing::planted_set(), lm, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_TRUE(r.model);
  EXPECT_EQ(r.clips, 40u);
  EXPECT_EQ(r.failed, 0u);
  // The photograph's own frame (real minus itself there, whatever the offset) is left out of
  // the fit, so the offsets are the planted ones.
  EXPECT_LT((r.model->weights.topRows(kModes).transpose() - planted_map()).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((r.model->weights.row(kModes).transpose() - kConstant).cwiseAbs().maxCoeff(), 0.002);
  EXPECT_LT(r.rms_after, 0.1 * r.rms_before);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("rest: 40 training clips (0 left out)"), std::string::npos) << lines.back();
}

TEST(RestStage, RecoversAPlantedSettling) {
  const LandmarkModel lm = two_mode_landmarks();
  Eigen::Matrix2d settle;
  settle << 0.0, -0.5,  //
      0.3, 0.0;
  const RestStageResult r =
      run_rest_stage(planted_clips(lm, 40, 4, 25.0, settle), synth::testing::planted_set(), lm, [](const std::string&) {});
  ASSERT_TRUE(r.model);
  ASSERT_EQ(r.model->settle_weights.rows(), kModes + 1);
  EXPECT_LT((r.model->settle_weights.topRows(kModes).transpose() - settle).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((r.model->weights.topRows(kModes).transpose() - planted_map()).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT(r.rms_after, 0.1 * r.rms_before);
  // Without it planted, none is found (the negative control).
  const RestStageResult flat =
      run_rest_stage(planted_clips(lm, 40, 4), synth::testing::planted_set(), lm, [](const std::string&) {});
  ASSERT_TRUE(flat.model);
  EXPECT_LT(flat.model->settle_weights.topRows(kModes).cwiseAbs().maxCoeff(), 0.02);  // planted: 0.3 and 0.5
}

TEST(RestStage, SynthesizesAtEachTracksOwnRate) {
  // Real alphas at 50 fps: synthesis at a fixed 25 fps would compare frame t with time 2t, and
  // the mean offsets would pick up the planted trajectory itself.
  const LandmarkModel lm = two_mode_landmarks();
  const RestStageResult r = run_rest_stage(planted_clips(lm, 40, 3, 50.0), synth::testing::planted_set(), lm,
                                           [](const std::string&) {});
  ASSERT_TRUE(r.model);
  EXPECT_LT((r.model->weights.topRows(kModes).transpose() - planted_map()).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((r.model->weights.row(kModes).transpose() - kConstant).cwiseAbs().maxCoeff(), 0.002);
}

TEST(RestStage, ClipsSynthesisRefusesAreLeftOutAndTooFewFitNothing) {
  const LandmarkModel lm = two_mode_landmarks();
  std::vector<RestClip> clips = planted_clips(lm, 12, 2);
  clips[3].phones.phones[1].end = clips[3].phones.phones[1].start - 0.1;  // breaks the timing contract
  std::vector<std::string> lines;
  const auto log = [&](const std::string& l) { lines.push_back(l); };
  RestStageResult r = run_rest_stage(clips, synth::testing::planted_set(), lm, log);
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.clips, 11u);
  ASSERT_TRUE(r.model);  // 11 >= 3 (N + 1) = 9
  bool named = false;
  for (const auto& l : lines) named = named || l.find("rest: clip3 left out") != std::string::npos;
  EXPECT_TRUE(named);

  clips.resize(9);  // 8 usable
  lines.clear();
  r = run_rest_stage(clips, synth::testing::planted_set(), lm, log);
  EXPECT_FALSE(r.model);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("8 training clips with phones and a track, 9 needed"), std::string::npos) << lines.back();
}

}  // namespace
}  // namespace likeness::train
