// The committed GRID s1 models synthesize any English phone sequence, GRID's unseen phones
// (ZH OY NG HH SH UH ER) included, at the output rates a player uses.
#include <gtest/gtest.h>

#include <filesystem>

#include "avatar/hmm/model_file.h"
#include "avatar/speech/phone_set.h"
#include "avatar/synth/synthesize.h"

namespace likeness::synth {
namespace {

const std::filesystem::path kModels = std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1";

const hmm::ModelSet& tied() {
  static const hmm::ModelSet set = hmm::load_model_set(kModels / "hmm_tied.txt", 27);
  return set;
}

// SIL, then each phone for 60..150 ms (varied), stressed and unstressed vowels alternating, SIL.
speech::PhoneTiming timing_of(const std::vector<std::string>& phones) {
  speech::PhoneTiming t;
  double at = 0.0;
  t.phones.push_back({"SIL", 0, at, at + 0.3});
  at += 0.3;
  for (size_t i = 0; i < phones.size(); ++i) {
    const double length = 0.06 + 0.01 * static_cast<double>(i % 10);
    t.phones.push_back({phones[i], static_cast<int>(i % 2), at, at + length});
    at += length;
  }
  t.phones.push_back({"SIL", 0, at, at + 0.4});
  t.duration = at + 0.4;
  return t;
}

void expect_plausible(const MotionTrack& track, const hmm::ModelSet& set, double fps, double duration) {
  EXPECT_EQ(track.frames(), frame_count(duration, fps));
  EXPECT_EQ(track.modes(), 9);
  ASSERT_TRUE(track.alphas.allFinite());
  // Within a few times the largest static mean of the set: no ringing or blow-up.
  double largest = 0.0;
  for (const hmm::State& s : set.states) largest = std::max(largest, s.mean.head(9).cwiseAbs().maxCoeff());
  EXPECT_LT(track.alphas.cwiseAbs().maxCoeff(), 3.0 * largest);
}

TEST(CommittedModelSynthesis, UnseenPhonesSynthesize) {
  const std::vector<std::string> unseen = {"ZH", "OY", "NG", "HH", "SH", "UH", "ER", "ZH", "ER", "OY"};
  for (const double fps : {25.0, 30.0, 60.0}) {
    const speech::PhoneTiming timing = timing_of(unseen);
    SynthesisOptions options;
    options.fps = fps;
    const MotionTrack track = synthesize_motion(tied(), timing, options);
    expect_plausible(track, tied(), fps, timing.duration);
  }
}

TEST(CommittedModelSynthesis, EveryCmuPhoneInSequence) {
  std::vector<std::string> phones = speech::cmu_phones();
  // And reversed, so every phone meets other neighbours (contexts the trees were not trained on).
  phones.insert(phones.end(), speech::cmu_phones().rbegin(), speech::cmu_phones().rend());
  const speech::PhoneTiming timing = timing_of(phones);
  const StateSequence seq = state_sequence(tied(), timing);
  EXPECT_EQ(seq.models.size(), timing.phones.size());
  for (const double fps : {25.0, 60.0}) {
    SynthesisOptions options;
    options.fps = fps;
    expect_plausible(synthesize_motion(tied(), timing, options), tied(), fps, timing.duration);
  }
  // The monophone set answers too (backoff to trained monophones).
  const hmm::ModelSet mono = hmm::load_model_set(kModels / "hmm_monophone.txt", 27);
  expect_plausible(synthesize_motion(mono, timing), mono, 30.0, timing.duration);
}

TEST(CommittedModelSynthesis, SpeechMovesTheFaceAndSilenceRests) {
  // A GRID-like sentence: the mouth moves during the words more than in the silences.
  const speech::PhoneTiming timing =
      timing_of({"B", "IH", "N", "B", "L", "UW", "AE", "T", "F", "AY", "V", "N", "AW"});
  SynthesisOptions options;
  options.fps = 25.0;
  const MotionTrack track = synthesize_motion(tied(), timing, options);
  const double speech_start = timing.phones[1].start, speech_end = timing.phones[timing.phones.size() - 2].end;
  double speech_motion = 0.0, rest_motion = 0.0;
  int speech_frames = 0, rest_frames = 0;
  for (int f = 1; f < track.frames(); ++f) {
    const double t = f / options.fps, step = (track.alphas.row(f) - track.alphas.row(f - 1)).norm();
    if (t > speech_start + 0.1 && t < speech_end - 0.1) speech_motion += step, ++speech_frames;
    if (t < speech_start - 0.1 || t > speech_end + 0.15) rest_motion += step, ++rest_frames;
  }
  ASSERT_GT(speech_frames, 0);
  ASSERT_GT(rest_frames, 0);
  EXPECT_GT(speech_motion / speech_frames, 2.0 * rest_motion / rest_frames);
}

}  // namespace
}  // namespace likeness::synth
