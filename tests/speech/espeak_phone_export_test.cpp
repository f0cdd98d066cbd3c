// PhoneTiming written as HTK .lab and Praat TextGrid, read back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/phone_export.h"

namespace likeness::speech {
namespace {

namespace fs = std::filesystem;

struct LabLine {
  int64_t start, end;
  std::string label;
};

// A tiny HTK label reader: "start end label" per line, integers in 100 ns.
std::vector<LabLine> read_lab(const std::string& text) {
  std::vector<LabLine> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    LabLine l{};
    std::string extra;
    if (!(fields >> l.start >> l.end >> l.label) || (fields >> extra)) throw Error("bad .lab line: " + line);
    out.push_back(l);
  }
  return out;
}

PhoneTiming planted() {
  PhoneTiming t;
  t.phones = {{"SIL", 0, 0.0, 0.1}, {"HH", 0, 0.1, 0.15}, {"AH", 0, 0.15, 0.2}, {"L", 0, 0.2, 0.25},
              {"OW", 1, 0.25, 0.4}, {"AW", 2, 0.4, 0.5123456}, {"SIL", 0, 0.5123456, 0.7}};
  t.duration = 0.7;
  return t;
}

// One directory per test: ctest runs them in parallel.
fs::path output_dir() {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "espeak_phone_export" /
                       testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

TEST(PhoneExport, Labels) {
  EXPECT_EQ(phone_label({"AW", 2, 0, 1}), "AW2");
  EXPECT_EQ(phone_label({"AW", 2, 0, 1}, PhoneLabel::kUnit), "AW");
  EXPECT_EQ(phone_label({"AH", 0, 0, 1}, PhoneLabel::kUnit), "AH0");
  EXPECT_EQ(phone_label({"OW", 2, 0, 1}, PhoneLabel::kUnit), "OW1");
  EXPECT_EQ(phone_label({"OW", 1, 0, 1}, PhoneLabel::kPhone), "OW");
  EXPECT_EQ(phone_label({"B", 0, 0, 1}), "B");
  EXPECT_EQ(phone_label({"SIL", 0, 0, 1}), "SIL");
}

TEST(PhoneExport, HtkLabelsParseBack) {
  const PhoneTiming t = planted();
  const fs::path path = output_dir() / "planted.lab";
  write_htk_labels(path, t);
  const auto lines = read_lab(read_file(path));
  ASSERT_EQ(lines.size(), t.phones.size());
  for (size_t k = 0; k < lines.size(); ++k) {
    EXPECT_EQ(lines[k].start, std::llround(t.phones[k].start * 1e7));
    EXPECT_EQ(lines[k].end, std::llround(t.phones[k].end * 1e7));
    if (k > 0) {
      EXPECT_EQ(lines[k].start, lines[k - 1].end);
    }
  }
  EXPECT_EQ(lines[4].label, "OW1");
  EXPECT_EQ(lines[5].end, 5123456);
  EXPECT_EQ(lines.back().label, "SIL");
  EXPECT_EQ(lines.back().end, 7000000);
}

// The interval tier of a long-format TextGrid: size, then xmin/xmax/text per interval.
struct Grid {
  double xmin = -1, xmax = -1;
  std::string tier_class, tier_name;
  size_t declared = 0;
  std::vector<std::tuple<double, double, std::string>> intervals;
};

Grid read_textgrid(const std::string& text) {
  Grid g;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line != "File type = \"ooTextFile\"") throw Error("not a TextGrid: " + line);
  std::getline(in, line);
  if (line != "Object class = \"TextGrid\"") throw Error("not a TextGrid: " + line);
  const std::regex number(R"(^\s*(xmin|xmax) = ([0-9.]+)\s*$)");
  const std::regex string_field(R"re(^\s*(class|name|text) = "(.*)"\s*$)re");
  const std::regex size(R"(^\s*intervals: size = ([0-9]+)\s*$)");
  double pending_min = 0, pending_max = 0;
  bool in_intervals = false;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, size)) {
      g.declared = std::stoul(m[1]);
      in_intervals = true;
    } else if (std::regex_match(line, m, number)) {
      const double v = std::stod(m[2]);
      if (!in_intervals && m[1] == "xmin") g.xmin = v;
      else if (!in_intervals) g.xmax = v;
      else if (m[1] == "xmin") pending_min = v;
      else pending_max = v;
    } else if (std::regex_match(line, m, string_field)) {
      if (m[1] == "class") g.tier_class = m[2];
      else if (m[1] == "name") g.tier_name = m[2];
      else g.intervals.emplace_back(pending_min, pending_max, m[2]);
    }
  }
  return g;
}

void expect_tiles(const Grid& g) {
  EXPECT_EQ(g.tier_class, "IntervalTier");
  EXPECT_EQ(g.tier_name, "phones");
  EXPECT_EQ(g.intervals.size(), g.declared);
  ASSERT_FALSE(g.intervals.empty());
  EXPECT_EQ(std::get<0>(g.intervals.front()), 0.0);
  EXPECT_DOUBLE_EQ(std::get<1>(g.intervals.back()), g.xmax);
  for (size_t k = 0; k < g.intervals.size(); ++k) {
    EXPECT_LT(std::get<0>(g.intervals[k]), std::get<1>(g.intervals[k]));
    if (k > 0) {
      EXPECT_EQ(std::get<0>(g.intervals[k]), std::get<1>(g.intervals[k - 1]));
    }
  }
}

TEST(PhoneExport, TextGridStructure) {
  const PhoneTiming t = planted();
  const fs::path path = output_dir() / "planted.TextGrid";
  write_praat_textgrid(path, t);
  const Grid g = read_textgrid(read_file(path));
  EXPECT_EQ(g.xmin, 0.0);
  EXPECT_DOUBLE_EQ(g.xmax, 0.7);
  expect_tiles(g);
  ASSERT_EQ(g.intervals.size(), t.phones.size());
  EXPECT_EQ(std::get<2>(g.intervals[4]), "OW1");
  EXPECT_DOUBLE_EQ(std::get<1>(g.intervals[5]), 0.5123456);
}

TEST(PhoneExport, GapsBecomeEmptyIntervalsAndDisorderIsAnError) {
  PhoneTiming gaps;
  gaps.phones = {{"B", 0, 0.2, 0.3}, {"IY", 1, 0.4, 0.5}};
  gaps.duration = 0.6;
  const Grid g = read_textgrid(praat_textgrid_text(gaps));
  expect_tiles(g);
  ASSERT_EQ(g.intervals.size(), 5u);  // "" B "" IY1 ""
  EXPECT_EQ(std::get<2>(g.intervals[0]), "");
  EXPECT_EQ(std::get<2>(g.intervals[3]), "IY1");
  EXPECT_EQ(read_lab(htk_label_text(gaps)).size(), 2u);

  PhoneTiming overlap;
  overlap.phones = {{"B", 0, 0.0, 0.3}, {"IY", 1, 0.2, 0.5}};
  EXPECT_THROW(htk_label_text(overlap), Error);
  EXPECT_THROW(praat_textgrid_text(overlap), Error);
  PhoneTiming backwards;
  backwards.phones = {{"B", 0, 0.3, 0.3}};
  EXPECT_THROW(htk_label_text(backwards), Error);

  const Grid empty = read_textgrid(praat_textgrid_text(PhoneTiming{}));
  expect_tiles(empty);
  EXPECT_EQ(empty.intervals.size(), 1u);
}

TEST(PhoneExport, UnwritablePathIsAnErrorAndAnOldFileIsReplacedWhole) {
  const fs::path blocker = output_dir() / "blocker";
  write_file_atomically(blocker, [](std::ostream& out) { out << "a file, not a directory"; });
  EXPECT_THROW(write_htk_labels(blocker / "x.lab", planted()), Error);
  EXPECT_THROW(write_praat_textgrid(blocker / "x.TextGrid", planted()), Error);

  const fs::path path = output_dir() / "replaced.lab";
  write_file_atomically(path, [](std::ostream& out) { out << "old contents that are longer than the new ones\n"; });
  PhoneTiming one;
  one.phones = {{"SIL", 0, 0.0, 0.5}};
  one.duration = 0.5;
  write_htk_labels(path, one);
  EXPECT_EQ(read_file(path), "0 5000000 SIL\n");
  for (const auto& entry : fs::directory_iterator(output_dir()))
    EXPECT_NE(entry.path().extension(), ".tmp") << "temporary left behind: " << entry.path();
}

TEST(PhoneExport, SynthesizedSpeechRoundTrips) {
  const SynthesizedSpeech s = EspeakSynthesizer().synthesize("Peter picked a pepper.");
  const fs::path lab = output_dir() / "peter.lab";
  const fs::path grid = output_dir() / "peter.TextGrid";
  write_htk_labels(lab, s.timing);
  write_praat_textgrid(grid, s.timing);
  const auto lines = read_lab(read_file(lab));
  ASSERT_EQ(lines.size(), s.timing.phones.size());
  EXPECT_EQ(lines.front().start, 0);
  EXPECT_EQ(lines.back().end, std::llround(s.timing.duration * 1e7));
  for (size_t k = 1; k < lines.size(); ++k) EXPECT_EQ(lines[k].start, lines[k - 1].end);
  const Grid g = read_textgrid(read_file(grid));
  expect_tiles(g);
  EXPECT_EQ(g.intervals.size(), s.timing.phones.size());
  EXPECT_NEAR(g.xmax, s.timing.duration, 1e-7);
}

}  // namespace
}  // namespace likeness::speech
