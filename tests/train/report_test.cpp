// The report stage on a planted model folder: the committed GRID s1 models (landmarks, basis,
// HMM sets), planted alphas and logs, and one align file. Checks that report.md links every
// picture it wrote, that each decodes, that its numbers are the inputs' numbers, and that a
// missing input names its file.
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/hmm/model_file.h"
#include "avatar/train/model_files.h"
#include "avatar/train/pipeline.h"
#include "avatar/common/plot.h"
#include "avatar/train/report_logs.h"
#include "avatar/train/report_stage.h"
#include "tests/support/expect_error.h"

namespace likeness::train {
namespace {

namespace fs = std::filesystem;

const fs::path kCommitted = fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1";
constexpr const char* kDevClip = "bbaf2n";  // "bin blue at f two now"
constexpr const char* kAlign =
    "0 23750 sil\n23750 29500 bin\n29500 34000 blue\n34000 35500 at\n35500 41000 f\n41000 47250 two\n"
    "47250 53000 now\n53000 74500 sil\n";

struct Planted {
  fs::path root, model, work, data;
  ReportOptions options() const { return {model, work, data}; }
};

// A model folder as the earlier stages leave it, under the test output folder.
Planted plant(const std::string& name) {
  Planted p;
  p.root = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "report_test" / name;
  fs::remove_all(p.root);
  p.model = p.root / "model";
  p.work = p.root / "work";
  p.data = p.root / "data";
  fs::create_directories(p.model);
  for (const char* f : {"landmarks.txt", "motion_basis.txt", "hmm_monophone.txt", "hmm_tied.txt"})
    fs::copy_file(kCommitted / f, p.model / f);

  // Three clips of 75 frames; the second is the dev clip. Smooth, speech-like curves, larger in
  // the low modes, with the jaw mode (1) mostly positive.
  std::vector<ClipAlphas> alphas;
  for (const char* id : {"bbaf3s", kDevClip, "bbal6n"}) {
    ClipAlphas c{id, Eigen::MatrixXd(75, 9)};
    for (int f = 0; f < 75; ++f)
      for (int k = 0; k < 9; ++k)
        c.alphas(f, k) = (f < 12 || f > 66 ? 0.02 : 0.25 / (k + 1)) * std::sin(0.25 * f + k) + (k == 0 ? 0.1 : 0.0);
    alphas.push_back(std::move(c));
  }
  save_alphas(alphas, 9, p.work / "alphas.txt");

  TrackLog track;
  track.clips_listed = 4;
  track.tracked = 3;
  track.dropped = 1;
  track.frames_interpolated = 7;
  track.dropped_clips = {{"bbaz9x", "planted: 31% of frames without a face"}};
  track.corpus_errors = {"data/video/lgaz8p.mp4: planted: no align file"};
  save_track_log(track, p.work / "track_summary.txt");
  save_motion_log({3, 220, 5}, p.work / "motion_summary.txt");

  HmmLog hmm;
  hmm.train_clips = 2;
  hmm.dev_clips = 1;
  hmm.unknown_word_clips = 3;
  hmm.triphones_seen = 12;
  hmm.states_before_tying = 40;
  hmm.tied_states = int(hmm::load_model_set(p.model / "hmm_tied.txt").states.size());
  hmm.dev_monophone_ll = 61.25;
  hmm.dev_tied_ll = 62.5;
  hmm.dev_ids = {kDevClip};
  const char* stages[] = {"monophone", "monophone+align", "triphone", "tied"};
  for (int s = 0; s < 4; ++s)
    for (int i = 1; i <= 2; ++i)
      hmm.passes.push_back({std::string(stages[s]) + " " + std::to_string(i) + "/2", 70.0 + s + 0.5 * i, 2, 0});
  hmm.trees.push_back({"B", 0, 9, 3, 123.5, "R_VowelFront"});
  save_hmm_log(hmm, p.work / "hmm_log.txt");
  save_stage_times({{"track", 12.5, 300.0, "ran"}, {"motion", 1.25, 310.0, "earlier"}}, p.work / "stage_times.txt");

  fs::create_directories(p.data / "align");
  write_file_atomically(p.data / "align" / (std::string(kDevClip) + ".align"), [](std::ostream& o) { o << kAlign; });
  return p;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> linked_images(const std::string& markdown) {
  std::vector<std::string> links;
  const std::regex image(R"(!\[[^\]]*\]\(([^)]+)\))");
  for (auto it = std::sregex_iterator(markdown.begin(), markdown.end(), image); it != std::sregex_iterator(); ++it)
    links.push_back((*it)[1]);
  return links;
}

// Whether the report's variance table has one row per mode of `model` with its numbers, to the
// printed precision (6 significant digits; percentages to 2 decimals).
bool variance_rows_match(const std::string& markdown, const LandmarkModel& model) {
  const std::regex row(R"(\n\| (\d+) \| ([0-9.e+-]+) \| ([0-9.]+) \| ([0-9.]+) \|)");
  int rows = 0;
  double cumulative = 0.0;
  for (auto it = std::sregex_iterator(markdown.begin(), markdown.end(), row); it != std::sregex_iterator(); ++it) {
    const int k = std::stoi((*it)[1]) - 1;
    if (k != rows || k >= model.variances.size()) return false;
    const double v = model.variances[k], share = 100.0 * v / model.total_variance;
    cumulative += share;
    if (std::abs(std::stod((*it)[2]) - v) > 1e-5 * v) return false;
    if (std::abs(std::stod((*it)[3]) - share) > 0.0051) return false;
    if (std::abs(std::stod((*it)[4]) - cumulative) > 0.0051) return false;
    ++rows;
  }
  return rows == model.variances.size();
}

TEST(ReportStage, LinksEveryPictureItWritesAndEachDecodes) {
  const Planted p = plant("pictures");
  const ReportResult r = run_report_stage(p.options(), [](const std::string&) {});
  ASSERT_TRUE(fs::exists(p.model / "report.md"));
  EXPECT_EQ(r.report, p.model / "report.md");
  const std::string md = read_text(r.report);
  const std::vector<std::string> links = linked_images(md);
  EXPECT_EQ(links.size(), 4u);
  std::set<fs::path> linked;
  for (const auto& l : links) {
    const fs::path file = p.model / l;
    linked.insert(file);
    const cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty()) << l;
    EXPECT_GE(image.cols, 600) << l;
    EXPECT_GE(image.rows, 400) << l;
    EXPECT_LE(image.cols, 2000) << l;
    EXPECT_LE(image.rows, 2000) << l;
    // Not a blank page: a figure has a fair amount of ink.
    cv::Mat grey;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(grey < 200), image.total() / 100) << l;
  }
  // Every PNG in report/ is linked, and the stage says it wrote exactly those.
  std::set<fs::path> on_disk(r.figures.begin(), r.figures.end());
  for (const auto& e : fs::directory_iterator(p.model / "report")) EXPECT_TRUE(linked.count(e.path())) << e.path();
  EXPECT_EQ(on_disk, linked);
}

TEST(ReportStage, VarianceTableIsLandmarksTxt) {
  const Planted p = plant("variance");
  run_report_stage(p.options(), [](const std::string&) {});
  const std::string md = read_text(p.model / "report.md");
  const LandmarkModel model = load_landmark_model(p.model / "landmarks.txt");
  EXPECT_TRUE(variance_rows_match(md, model));
  // Negative control: the check fails for a model whose mode 3 has a 1% larger variance.
  LandmarkModel other = model;
  other.variances[2] *= 1.01;
  EXPECT_FALSE(variance_rows_match(md, other));
}

TEST(ReportStage, CountsReasonsAndScoresComeFromTheLogs) {
  const Planted p = plant("counts");
  const ReportResult r = run_report_stage(p.options(), [](const std::string&) {});
  const std::string md = read_text(r.report);
  for (const char* expected :
       {"| clips listed | 4 |", "| clips dropped | 1 |", "`bbaz9x`: planted: 31% of frames without a face",
        "data/video/lgaz8p.mp4: planted: no align file", "| 3 / 220 / 5 |", "| alphas.txt: clips / frames | 3 / 225 |",
        "| clips with a word missing from the dictionary (not used) | 3 |", "| monophone (`hmm_monophone.txt`) | 61.2500 |",
        "| tied-state (`hmm_tied.txt`) | 62.5000 |", "| track | 12.50 | 300.0 | this run |",
        "| motion | 1.25 | 310.0 | an earlier run |", "\"bin blue at f two now\""})
    EXPECT_NE(md.find(expected), std::string::npos) << expected;
  // The tied-state count is the committed file's.
  const auto tied = hmm::load_model_set(p.model / "hmm_tied.txt");
  EXPECT_NE(md.find("**" + std::to_string(tied.states.size()) + " tied states**"), std::string::npos);
  EXPECT_NE(md.find("- " + std::to_string(tied.trees.size()) + " trees (one per"), std::string::npos);
  // The logged gain of B's first tree reaches the table.
  EXPECT_NE(md.find("| 123.5 |"), std::string::npos);
  EXPECT_EQ(r.clip_id, kDevClip);
}

TEST(ReportStage, PhonesCoverTheClipFromSilenceToSilence) {
  const Planted p = plant("phones");
  run_report_stage(p.options(), [](const std::string&) {});
  const std::string md = read_text(p.model / "report.md");
  const size_t block = md.find("```\nSIL [0,");
  ASSERT_NE(block, std::string::npos) << "no phone list starting with SIL at frame 0";
  const size_t end = md.find("```", block + 3);
  const std::string phones = md.substr(block, end - block);
  EXPECT_NE(phones.find("SIL ["), phones.rfind("SIL [")) << "SIL at both ends";
  EXPECT_NE(phones.find(",75)"), std::string::npos) << "the last phone ends at the clip's last frame";
  for (const char* phone : {"B [", "IH1 [", "F [", "AW ["}) EXPECT_NE(phones.find(phone), std::string::npos) << phone;
}

TEST(ReportStage, MissingInputNamesTheFile) {
  struct Case {
    fs::path file;
    const char* stage;
  };
  const Planted p = plant("missing");  // the paths; each case plants afresh in the same place
  for (const Case& c : {Case{p.model / "landmarks.txt", "motion stage"}, Case{p.work / "hmm_log.txt", "hmm stage"},
                        Case{p.work / "track_summary.txt", "track stage"},
                        Case{p.data / "align" / "bbaf2n.align", "corpus"}}) {
    const Planted q = plant("missing");
    fs::remove(c.file);
    EXPECT_ERROR_CONTAINS(run_report_stage(q.options(), [](const std::string&) {}), c.file.string(), c.stage)
        << "without " << c.file;
    EXPECT_FALSE(fs::exists(q.model / "report.md")) << "no report from incomplete inputs";
  }
}

TEST(ReportStage, CorruptLogNamesFileAndLine) {
  const Planted p = plant("corrupt");
  write_file_atomically(p.work / "hmm_log.txt", [](std::ostream& o) {
    o << "likeness-hmm-log 1\ntrain_clips 2\npass seventy 2 0 monophone 1/6\n";
  });
  ASSERT_ERROR_CONTAINS(run_report_stage(p.options(), [](const std::string&) {}), (p.work / "hmm_log.txt").string())
      << "a corrupt hmm log was accepted";
}

TEST(ReportLogs, RoundTrip) {
  const Planted p = plant("roundtrip");
  const TrackLog t = load_track_log(p.work / "track_summary.txt");
  EXPECT_EQ(t.clips_listed, 4u);
  ASSERT_EQ(t.dropped_clips.size(), 1u);
  EXPECT_EQ(t.dropped_clips[0].reason, "planted: 31% of frames without a face");
  ASSERT_EQ(t.corpus_errors.size(), 1u);
  const HmmLog h = load_hmm_log(p.work / "hmm_log.txt");
  ASSERT_EQ(h.passes.size(), 8u);
  EXPECT_EQ(h.passes[3].step, "monophone+align 2/2");
  EXPECT_EQ(pass_stage(h.passes[3].step), "monophone+align");
  EXPECT_DOUBLE_EQ(h.passes[3].log_likelihood_per_frame, 72.0);
  ASSERT_EQ(h.trees.size(), 1u);
  EXPECT_EQ(h.trees[0].root_question, "R_VowelFront");
  EXPECT_EQ(h.dev_ids, std::vector<std::string>{kDevClip});
  const MotionLog m = load_motion_log(p.work / "motion_summary.txt");
  EXPECT_EQ(m.frames_held, 5u);
}

TEST(ReportLogs, StageTimerMarksEarlierRunsAndKeepsThemForUpToDateStages) {
  const Planted p = plant("timer");
  const fs::path path = p.work / "times.txt";
  {
    StageTimer first(path);
    first.begin();
    first.end("motion", false);
    first.begin();
    first.end("hmm", false);
  }
  const double motion_before = load_stage_times(path)[0].seconds;
  StageTimer second(path);
  auto times = load_stage_times(path);
  ASSERT_EQ(times.size(), 2u);
  EXPECT_EQ(times[0].status, "earlier");  // already on disk before this run's stages end
  second.begin();
  second.end("motion", /*up_to_date=*/true);
  second.begin();
  second.end("hmm", /*up_to_date=*/false);
  second.begin();
  second.end("report", false);
  times = load_stage_times(path);
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(times[0].status, "earlier");
  EXPECT_EQ(times[0].seconds, motion_before);
  EXPECT_EQ(times[1].status, "ran");
  EXPECT_EQ(times[2].stage, "report");
  EXPECT_GT(times[2].peak_mb, 1.0);
}

TEST(ReportPipeline, ReportStageRunsByItself) {
  const Planted p = plant("pipeline");
  // The corpus needs the clip's video to list it; the report stage never opens it.
  write_file_atomically(p.data / "video" / "bbaf2n.mp4", [](std::ostream&) {});
  TrainOptions o;
  o.data_dir = p.data;
  o.model_dir = p.model;
  o.work_dir = p.work;
  o.stages = {"report"};
  const TrainReport r = run_training(o);
  EXPECT_EQ(r.report_path, p.model / "report.md");
  EXPECT_TRUE(fs::exists(r.report_path));
  const auto times = load_stage_times(p.work / "stage_times.txt");
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(times[0].status, "earlier");  // the planted "ran" of the track stage is an earlier run's now
  EXPECT_EQ(times[2].stage, "report");
  EXPECT_EQ(times[2].status, "ran");
  EXPECT_NE(read_text(r.report_path).find("| track | 12.50 | 300.0 | an earlier run |"), std::string::npos);
}

TEST(Plot, NiceTicksAndLabels) {
  double step = 0;
  EXPECT_EQ(plot::nice_ticks(0, 100, 5, &step), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(step, 20);
  const auto ticks = plot::nice_ticks(67.1, 86.3, 6, &step);
  EXPECT_EQ(step, 5);
  EXPECT_EQ(ticks.front(), 70);
  EXPECT_EQ(ticks.back(), 85);
  EXPECT_EQ(plot::tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(plot::tick_label(80, 10), "80");
  EXPECT_EQ(plot::tick_label(-0.5, 0.5), "-0.5");
  EXPECT_TRUE(plot::nice_ticks(1, 1, 5).empty());
}

}  // namespace
}  // namespace likeness::train
