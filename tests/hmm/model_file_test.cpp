// Model file: an exact round trip of a clustered set, and a clear error (file, line, cause) for
// each kind of corruption.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/hmm/clustering.h"
#include "avatar/hmm/model_file.h"
#include "avatar/hmm/questions.h"
#include "avatar/hmm/triphones.h"
#include "tests/hmm/planted_hmm.h"
#include "tests/support/expect_error.h"

namespace likeness::hmm {
namespace {

// The planted set plus triphones of A and B, clustered: states, tied transitions, questions, trees.
ModelSet clustered_example() {
  ModelSet set = testing::planted_three_models();
  const std::vector<std::string> phones = {"SIL", "A", "B", "A", "A", "SIL", "B", "B", "SIL"};
  const std::vector<std::vector<std::string>> transcriptions = {triphone_transcription(phones)};
  clone_triphones(set, transcriptions);
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (State& s : set.states) {
    s.mean += Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 0.3;
    s.occupancy = 50.0 + 10.0 * std::abs(normal(rng));
  }
  // LL_/RR_ questions too: a quinphone set's questions must survive the file (the trees here are
  // over triphone names, where the far phones read as SIL).
  const std::vector<Question> questions = {{"L_A", Context::Left, {"A"}},
                                           {"R_B", Context::Right, {"B"}},
                                           {"L_SIL", Context::Left, {"SIL"}},
                                           {"LL_A", Context::LeftLeft, {"A"}},
                                           {"RR_B", Context::RightRight, {"B"}}};
  cluster_states(set, questions, {0.1, 10.0});
  return set;
}

void expect_equal(const ModelSet& a, const ModelSet& b) {
  ASSERT_EQ(a.dim, b.dim);
  EXPECT_EQ(a.feature_fps, b.feature_fps);
  EXPECT_EQ(a.variance_floor, b.variance_floor);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (size_t s = 0; s < a.states.size(); ++s) {
    EXPECT_EQ(a.states[s].mean, b.states[s].mean) << s;
    EXPECT_EQ(a.states[s].variance, b.states[s].variance) << s;
    EXPECT_EQ(a.states[s].occupancy, b.states[s].occupancy) << s;
  }
  EXPECT_EQ(a.transitions, b.transitions);
  ASSERT_EQ(a.hmms.size(), b.hmms.size());
  for (const auto& [name, model] : a.hmms) {
    EXPECT_EQ(model.states, b.hmm(name).states) << name;
    EXPECT_EQ(model.transition, b.hmm(name).transition) << name;
  }
  ASSERT_EQ(a.questions.size(), b.questions.size());
  for (size_t q = 0; q < a.questions.size(); ++q) {
    EXPECT_EQ(a.questions[q].name, b.questions[q].name);
    EXPECT_EQ(a.questions[q].context, b.questions[q].context);
    EXPECT_EQ(a.questions[q].phones, b.questions[q].phones);
  }
  ASSERT_EQ(a.trees.size(), b.trees.size());
  for (size_t t = 0; t < a.trees.size(); ++t) {
    EXPECT_EQ(a.trees[t].centre, b.trees[t].centre);
    EXPECT_EQ(a.trees[t].position, b.trees[t].position);
    EXPECT_EQ(a.trees[t].transition, b.trees[t].transition);
    ASSERT_EQ(a.trees[t].nodes.size(), b.trees[t].nodes.size());
    for (size_t n = 0; n < a.trees[t].nodes.size(); ++n) {
      const TreeNode &x = a.trees[t].nodes[n], &y = b.trees[t].nodes[n];
      EXPECT_TRUE(x.question == y.question && x.yes == y.yes && x.no == y.no && x.state == y.state) << t << " " << n;
    }
  }
}

std::filesystem::path output_dir() {
  const std::filesystem::path dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "hmm";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(ModelFile, RoundTripIsExact) {
  ModelSet set = clustered_example();
  set.feature_fps = 100.0;
  ASSERT_FALSE(set.trees.empty());
  int splits = 0;
  for (const StateTree& t : set.trees) splits += t.nodes.size() > 1;
  ASSERT_GT(splits, 0) << "the example should hold internal nodes";
  const std::filesystem::path path = output_dir() / "round_trip.hmm";
  save_model_set(set, path);
  const ModelSet loaded = load_model_set(path, 3);
  expect_equal(set, loaded);
  EXPECT_EQ(format_model_set(loaded), read_file(path));
  EXPECT_EQ(loaded.context_width(), 2) << "its LL_/RR_ questions make it a quinphone set";
}

// Each case edits one line of a good file (the first line starting with `prefix`) and expects an
// error naming the file, that line, and the cause.
struct Corruption {
  std::string label, prefix;
  std::function<std::string(const std::string&)> edit;
  std::string cause;
};

std::string replace_word(const std::string& line, size_t index, const std::string& word) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  words.at(index) = word;
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

TEST(ModelFile, EachCorruptionHasAClearError) {
  const std::string good = format_model_set(clustered_example());
  const std::vector<Corruption> cases = {
      {"magic", "likeness-hmm", [](auto&) { return std::string("likeness-mesh 1"); }, "bad magic"},
      {"version", "likeness-hmm", [](auto&) { return std::string("likeness-hmm 3"); }, "unsupported HMM file version '3'"},
      {"zero rate", "fps", [](auto&) { return std::string("fps 0"); }, "frame rate must be in (0, 1000]"},
      {"rate words", "fps", [](auto&) { return std::string("fps 25 1"); }, "'fps <frames per second>'"},
      {"missing rate", "fps", [](auto&) { return std::string("floor 1 1 1"); }, "expected 'fps', found 'floor'"},
      {"dimension count", "dim", [](auto&) { return std::string("dim 0"); }, "dimension must be positive"},
      {"short mean", "mean", [](const std::string& l) { return l.substr(0, l.rfind(' ')); }, "expected 3 values, found 2"},
      {"long var", "var", [](const std::string& l) { return l + " 1"; }, "expected 3 values, found 4"},
      {"zero variance", "var", [](const std::string& l) { return replace_word(l, 2, "0"); }, "variance value 1 is 0, not positive"},
      {"negative variance", "var", [](const std::string& l) { return replace_word(l, 1, "-0.5"); }, "is -0.5, not positive"},
      {"NaN mean", "mean", [](const std::string& l) { return replace_word(l, 1, "nan"); }, "not a finite number"},
      {"text mean", "mean", [](const std::string& l) { return replace_word(l, 3, "1.0x"); }, "not a finite number"},
      {"state order", "state 1", [](const std::string& l) { return replace_word(l, 1, "7"); }, "expected state index 1, found 7"},
      {"row sum", "0 1 0 0", [](auto&) { return std::string("0 0.5 0 0"); }, "sums to 0.5"},
      {"hmm state index", "hmm A ", [](const std::string& l) { return replace_word(l, 4, "999"); }, "state index 999 is out of range"},
      {"hmm transition index", "hmm A ", [](const std::string& l) { return replace_word(l, 2, "99"); }, "transition index 99 is out of range"},
      {"hmm state count", "hmm A ", [](const std::string& l) { return replace_word(l, 3, "3") + " 0"; }, "has 3 states but transition"},
      {"duplicate hmm", "hmm B ", [](const std::string& l) { return replace_word(l, 1, "A"); }, "duplicate HMM 'A'"},
      {"question context", "question L_", [](const std::string& l) { return replace_word(l, 2, "X"); }, "context must be L, R, LL or RR"},
      {"leaf state", "leaf", [](const std::string& l) { return replace_word(l, 1, "-1"); }, "leaf state index -1 is out of range"},
      {"node question", "node", [](const std::string& l) { return replace_word(l, 1, "5"); }, "question index 5 is out of range"},
      {"node cycle", "node", [](const std::string& l) { return replace_word(l, 2, "0"); }, "'yes' child 0 is out of range"},
      {"node keyword", "leaf", [](auto&) { return std::string("lief 0"); }, "expected 'node' or 'leaf'"},
      {"section order", "hmms", [](auto&) { return std::string("trees 0"); }, "expected 'hmms', found 'trees'"},
      {"trailing", "end", [](auto&) { return std::string("end\nextra"); }, "unexpected content after 'end'"},
  };
  for (const Corruption& c : cases) {
    std::istringstream in(good);
    std::string text, line;
    int number = 0, edited = 0;
    while (std::getline(in, line)) {
      ++number;
      if (edited == 0 && line.rfind(c.prefix, 0) == 0) line = c.edit(line), edited = number;
      text += line + "\n";
    }
    ASSERT_GT(edited, 0) << c.label << ": no line starts with '" << c.prefix << "'";
    EXPECT_ERROR_CONTAINS(parse_model_set(text, "corrupt.hmm"),
                          "corrupt.hmm:" + std::to_string(edited + (c.label == "trailing")) + ": ", c.cause)
        << c.label;
  }
}

// Models saved before the frame rate was recorded (version 1) still load, as 25 fps (GRID video).
TEST(ModelFile, VersionOneLoadsAtTwentyFiveFramesPerSecond) {
  ModelSet set = clustered_example();
  set.feature_fps = 100.0;
  std::string text = format_model_set(set);
  const size_t rate = text.find("fps 100\n");
  ASSERT_NE(rate, std::string::npos) << "the writer must record the rate";
  text.erase(rate, std::string("fps 100\n").size());
  text.replace(0, text.find('\n'), "likeness-hmm 1");
  const ModelSet old = parse_model_set(text, "old.hmm");
  EXPECT_EQ(old.feature_fps, 25.0);
  EXPECT_EQ(old.states.size(), set.states.size());
  // The same text claiming version 2 lacks its rate line and is refused.
  text.replace(0, text.find('\n'), "likeness-hmm 2");
  EXPECT_THROW(parse_model_set(text, "old.hmm"), Error);
}

TEST(ModelFile, TruncationAndDimensionMismatchAreCaught) {
  const std::string good = format_model_set(clustered_example());
  for (const double fraction : {0.0, 0.1, 0.5, 0.9}) {
    const std::string cut = good.substr(0, static_cast<size_t>(fraction * static_cast<double>(good.size())));
    EXPECT_THROW(parse_model_set(cut, "cut.hmm"), Error) << fraction;
  }
  // Cut exactly before the closing line: only the missing "end" tells.
  EXPECT_ERROR_CONTAINS(parse_model_set(good.substr(0, good.rfind("end\n")), "cut.hmm"),
                        "file ends early (truncated?) while expecting 'end'")
      << "loaded without its end";
  EXPECT_ERROR_CONTAINS(parse_model_set(good, "model.hmm", 27),
                        "model.hmm:2: model dimension 3 does not match the expected 27")
      << "a 3-dimensional model loaded as 27-dimensional";
  EXPECT_THROW(load_model_set(output_dir() / "does_not_exist.hmm"), Error);
}

TEST(ModelFile, SavingAnInvalidSetFailsAndLeavesTheFile) {
  const std::filesystem::path path = output_dir() / "kept.hmm";
  const ModelSet good = clustered_example();
  save_model_set(good, path);
  const std::string before = read_file(path);
  ModelSet bad = good;
  bad.states[0].variance[1] = 0.0;
  EXPECT_THROW(save_model_set(bad, path), Error);
  EXPECT_EQ(read_file(path), before);
}

}  // namespace
}  // namespace likeness::hmm
