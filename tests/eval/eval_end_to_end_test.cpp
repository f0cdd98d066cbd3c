// The whole evaluation on three shared GRID s1 clips (../shared/data/grid-s1, CC BY 4.0, Cooke
// et al. 2006) plus planted bad files in the same folder: real tracking (cached under the build
// tree), the real speech aligner, the committed models. It FAILS, not skips, when the data is
// missing (a silent skip would hide a broken checkout).
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/eval/aligner_timing.h"
#include "avatar/eval/eval_json.h"
#include "avatar/eval/eval_run.h"
#include "avatar/speech/phone_set.h"
#include "tests/support/expect_error.h"

namespace likeness::eval {
namespace {

namespace fs = std::filesystem;

const fs::path kGrid = LIKENESS_GRID_S1_DIR;
const char* const kClips[] = {"bbas3a", "bbbm2p", "bbif1a"};  // dev-split clips, each with B and M

// A folder of the evaluation's layout: links to three shared clips, and bad files beside them.
fs::path make_folder() {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "eval" / "end_to_end" / "data";
  fs::remove_all(dir);
  fs::create_directories(dir / "video");
  fs::create_directories(dir / "align");
  for (const char* id : kClips) {
    fs::create_symlink(kGrid / "video" / (std::string(id) + ".mp4"), dir / "video" / (std::string(id) + ".mp4"));
    fs::create_symlink(kGrid / "align" / (std::string(id) + ".align"), dir / "align" / (std::string(id) + ".align"));
  }
  // A corrupt video with a good align file; a video without align; an align without video.
  std::ofstream(dir / "video" / "bbaf2n.mp4") << "this is not an mp4 file";
  fs::copy_file(kGrid / "align" / "bbaf2n.align", dir / "align" / "bbaf2n.align");
  fs::copy_file(kGrid / "video" / "bbaf3s.mp4", dir / "video" / "bbaf3s.mp4");
  fs::copy_file(kGrid / "align" / "bbaf4p.align", dir / "align" / "bbaf4p.align");
  return dir;
}

TEST(EvalEndToEnd, ThreeSharedClipsWriteEveryFieldAndTheFullModelBeatsStatic) {
  ASSERT_TRUE(fs::is_directory(kGrid / "video")) << "GRID s1 data not found at " << kGrid;
  EvalOptions options;
  options.data_dir = make_folder();
  options.model_dir = fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1";
  // Kept between runs (the tracker re-checks it against each video): tracking is most of the
  // first run's time.
  options.work_dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "eval" / "end_to_end" / "work";
  options.timing = aligner_timing_factory();
  options.timing_name = "aligner";
  options.threads = 2;
  const EvalReport report = run_eval(options);
  const fs::path json_path = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "eval" / "end_to_end" / "eval.json";
  save_report(report_json(report, options), json_path);
  const nlohmann::json j = nlohmann::json::parse(read_file(json_path));

  ASSERT_EQ(j["clips"].size(), 3u) << j["skipped"].dump(2);
  ASSERT_EQ(j["skipped"].size(), 3u);
  std::map<std::string, std::string> skipped;
  for (const auto& s : j["skipped"]) skipped[s["id"]] = s["reason"];
  EXPECT_NE(skipped["bbaf2n"].find("tracking failed"), std::string::npos) << skipped["bbaf2n"];
  EXPECT_NE(skipped["bbaf3s"].find("no align file"), std::string::npos) << skipped["bbaf3s"];
  EXPECT_NE(skipped["bbaf4p"].find("no video"), std::string::npos) << skipped["bbaf4p"];

  const auto& s = j["summary"];
  for (const char* m : {"static", "viseme", "monophone", "full"}) {
    ASSERT_TRUE(s.contains(m)) << m;
    for (const char* field : {"mouth_rmse_iod", "aperture_r", "bilabial_closure", "aperture_lag_ms"})
      ASSERT_TRUE(s[m].contains(field)) << m << "." << field;
    EXPECT_TRUE(s[m]["mouth_rmse_iod"].is_number()) << m;
    EXPECT_TRUE(s[m]["bilabial_closure"].is_number()) << m;
    EXPECT_GE(s[m]["bilabial_segments"].get<int>(), 6) << m;  // each clip has a B and an M
  }
  // A static face has no aperture to correlate or to lag: undefined, written as null.
  EXPECT_TRUE(s["static"]["aperture_r"].is_null());
  EXPECT_TRUE(s["static"]["aperture_lag_ms"].is_null());
  for (const char* m : {"viseme", "monophone", "full"}) {
    EXPECT_TRUE(s[m]["aperture_r"].is_number()) << m;
    EXPECT_TRUE(s[m]["aperture_lag_ms"].is_number()) << m;
  }
  for (const char* field : {"align_word_median_ms", "align_word_p90_ms", "speech_rtf", "text_rtf"})
    EXPECT_TRUE(s[field].is_number()) << field;
  EXPECT_EQ(s["word_boundaries"].get<int>(), 3 * 2 * 6);  // six words a clip, two boundaries each

  // The full model moves the mouth the way the speaker did: closer than the rest shape held
  // still (measured 0.027 against 0.051 IOD with the rest offset, 0.032 against 0.056 without),
  // and its aperture rises and falls with the real one (measured r 0.85 on these three clips,
  // 2026-12-15; docs/evaluation.md says what limits it).
  EXPECT_LT(s["full"]["mouth_rmse_iod"].get<double>(), s["static"]["mouth_rmse_iod"].get<double>());
  EXPECT_GT(s["full"]["aperture_r"].get<double>(), 0.2);
  // The aligner finds GRID's words near the corpus' boundaries (data.md: median about 10 ms).
  EXPECT_LT(s["align_word_median_ms"].get<double>(), 40.0);

  // The committed models carry a rest offset for this speaker: every clip's photograph is
  // neutralised (train/rest_offset.h).
  EXPECT_EQ(j["rest"], "neutralised");
  for (const auto& c : j["clips"]) EXPECT_TRUE(c["rest_neutralised"].get<bool>()) << c["id"];

  // The same clips moving from the first frame as tracked. The rest offset's constant part leaves
  // the lip opening alone (keep_lip_opening), so until the first spoken phone every method's
  // aperture is the photograph run's, and static (which does not settle) keeps its closures; by
  // the end of speech the settling has moved the lip opening too (rest_offset.h).
  EvalOptions photograph = options;
  photograph.neutralise_rest = false;
  const EvalReport photo_report = run_eval(photograph);
  const nlohmann::json p = report_json(photo_report, photograph);
  EXPECT_EQ(p["rest"], "photograph");
  for (const auto& c : p["clips"]) EXPECT_FALSE(c["rest_neutralised"].get<bool>()) << c["id"];
  // And the neutralised mouth is the closer one (measured on these clips: 0.0272 against 0.0324
  // IOD for full), which a wrong sign or target would undo.
  for (const char* m : {"viseme", "monophone", "full"})
    EXPECT_LT(s[m]["mouth_rmse_iod"].get<double>(), p["summary"][m]["mouth_rmse_iod"].get<double>()) << m;
  EXPECT_EQ(p["summary"]["static"]["bilabial_closure"].get<double>(), s["static"]["bilabial_closure"].get<double>());
  ASSERT_EQ(photo_report.clips.size(), report.clips.size());
  double settled = 0.0;  // the largest change of a method's aperture after speech
  for (size_t i = 0; i < report.clips.size(); ++i) {
    const ClipEval& neutral = report.clips[i];
    const ClipEval& photo = photo_report.clips[i];
    const auto spoken = [](const speech::TimedPhone& ph) { return ph.phone != speech::kSilence; };
    const auto first = std::find_if(neutral.timing.phones.begin(), neutral.timing.phones.end(), spoken);
    const auto last = std::find_if(neutral.timing.phones.rbegin(), neutral.timing.phones.rend(), spoken);
    ASSERT_NE(first, neutral.timing.phones.end());
    for (const char* m : {"static", "viseme", "monophone", "full"}) {
      const auto& a = neutral.methods.at(m).aperture;
      const auto& b = photo.methods.at(m).aperture;
      ASSERT_EQ(a.size(), b.size()) << m;
      for (size_t f = 0; f < a.size(); ++f) {
        const double t = double(f) / 25.0;  // GRID's video rate, which eval scores at
        if (t <= first->start || std::string(m) == "static")
          EXPECT_NEAR(a[f], b[f], 1e-3) << neutral.id << " " << m << " frame " << f;
        else if (t >= last->end)
          settled = std::max(settled, std::abs(a[f] - b[f]));
      }
    }
  }
  // IOD; measured 0.013 on these clips, where what the linear projection leaves of the constant
  // part along the opening was 0.0002 in the frames a 1e-9 tolerance listed (hence 1e-3 above).
  EXPECT_GT(settled, 0.005);

  // The speech path without the transcript: the words are recognised first, scored against the
  // align file's, and the closures are counted on the transcript's own p, b and m segments, so
  // exactly as many as above.
  EvalOptions heard = options;
  heard.timing = aligner_timing_factory({}, true);
  heard.timing_name = "recognised";
  heard.methods = {"static", "full"};
  heard.text_path = false;
  const nlohmann::json h = report_json(run_eval(heard), heard);
  ASSERT_EQ(h["clips"].size(), 3u) << h["skipped"].dump(2);
  EXPECT_EQ(h["timing"], "recognised");
  EXPECT_EQ(h["summary"]["recognised_clips"].get<int>(), 3);
  int errors = 0, words = 0;
  for (const auto& c : h["clips"]) {
    EXPECT_FALSE(c["recognised"].get<std::string>().empty()) << c["id"];
    EXPECT_EQ(c["reference_words"].get<int>(), 6) << c["id"];
    errors += c["word_errors"].get<int>();
    words += c["reference_words"].get<int>();
  }
  EXPECT_DOUBLE_EQ(h["summary"]["word_error_rate"].get<double>(), double(errors) / words);
  EXPECT_EQ(h["summary"]["full"]["bilabial_segments"], s["full"]["bilabial_segments"]);
  EXPECT_TRUE(h["summary"]["full"]["aperture_r"].is_number());
  EXPECT_TRUE(h["summary"]["speech_rtf"].is_number());
  EXPECT_FALSE(j["summary"].contains("word_error_rate"));  // the transcript run recognises nothing

  // Planted hearings over the corpus timing: the first clip heard right, the second without its
  // first word, the third not at all (recognition failed: skipped, and its six words all count).
  EvalOptions planted = heard;
  planted.timing = [] {
    struct Planted final : TimingSource {
      std::unique_ptr<TimingSource> corpus = corpus_timing_factory()();
      ClipSpeech timing(const EvalClip& clip, double seconds) override {
        if (clip.id == kClips[2]) throw RecognitionFailed("clip '" + clip.id + "': planted: nothing heard");
        ClipSpeech out = corpus->timing(clip, seconds);
        const std::string words = clip.transcript();
        out.recognised = clip.id == kClips[0] ? words : words.substr(words.find(' ') + 1);
        return out;
      }
    };
    return std::unique_ptr<TimingSource>(std::make_unique<Planted>());
  };
  planted.threads = 1;  // one source: corpus_timing_factory's sources are made on one thread
  const nlohmann::json q = report_json(run_eval(planted), planted);
  ASSERT_EQ(q["clips"].size(), 2u) << q["skipped"].dump(2);
  EXPECT_EQ(q["summary"]["recognised_clips"].get<int>(), 2);
  EXPECT_EQ(q["summary"]["recognition_failures"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(q["summary"]["word_error_rate"].get<double>(), (0.0 + 1 + 6) / 18);
  EXPECT_EQ(q["clips"][1]["word_errors"].get<int>(), 1);

  for (const auto& c : j["clips"]) {
    EXPECT_EQ(c["frames"].get<int>(), 75) << c["id"];
    EXPECT_NEAR(c["synth_frames"].get<int>(), 75, 1) << c["id"];
    EXPECT_EQ(c["methods"].size(), 4u);
    EXPECT_GT(c["methods"]["full"]["frames_compared"].get<int>(), 70);
  }
}

TEST(EvalEndToEnd, AnEmptyFolderIsAClearError) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "eval" / "end_to_end" / "empty";
  fs::remove_all(dir);
  fs::create_directories(dir / "video");
  fs::create_directories(dir / "align");
  EvalOptions options;
  options.data_dir = dir;
  options.model_dir = fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1";
  options.timing = aligner_timing_factory();
  ASSERT_ERROR_CONTAINS(run_eval(options), "no clip to evaluate");
}

}  // namespace
}  // namespace likeness::eval
