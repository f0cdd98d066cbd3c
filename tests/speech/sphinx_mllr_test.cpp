// The aligner's MLLR speaker adaptation (SphinxModelPaths::mllr, AlignerOptions::acoustic_mllr):
// bad transform files are refused with a likeness::Error naming file, line and cause before
// PocketSphinx reads them (its reader checks little, and some of its failures call exit()); an
// identity transform aligns exactly as no transform, and a real change to the means changes the
// acoustic fit (the negative control: proof that the transform is applied at all).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "avatar/common/error.h"
#include "avatar/speech/espeak_synthesizer.h"
#include "avatar/speech/speech_aligner.h"
#include "avatar/speech/sphinx_decoder.h"
#include "tests/support/expect_error.h"

namespace likeness::speech {
namespace {

namespace fs = std::filesystem;

const fs::path kAcousticModel = AlignerOptions{}.acoustic_model;

fs::path scratch_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "sphinx_mllr";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// A transform in mllr_solve's layout for en-us (one class, 3 streams of 13): A = scale * I,
// b = `bias` on the first coefficient of stream 0, h = 1.
std::string transform_text(double scale, double bias, int streams = 3, int length = 13, int values_cut = 0) {
  std::ostringstream out;
  out << "1\n" << streams << "\n";
  int written = 0;
  const int total = streams * (length * length + 2 * length) - values_cut;
  const auto put = [&](double v) {
    if (written++ < total) out << v << ' ';
  };
  for (int s = 0; s < streams; ++s) {
    out << length << "\n";
    for (int r = 0; r < length; ++r) {
      for (int c = 0; c < length; ++c) put(r == c ? scale : 0.0);
      out << "\n";
    }
    for (int c = 0; c < length; ++c) put(s == 0 && c == 0 ? bias : 0.0);
    out << "\n";
    for (int c = 0; c < length; ++c) put(1.0);
    out << "\n";
  }
  return out.str();
}

// The decoder checks the transform when it is built.
void load_with_mllr(const fs::path& mllr) {
  SphinxDecoder d(SphinxModelPaths{kAcousticModel, AlignerOptions{}.dictionary, {}, mllr});
}

void expect_refused(const std::string& name, const std::string& text, const std::string& cause) {
  const fs::path p = scratch_file(name, text);
  EXPECT_ERROR_CONTAINS(load_with_mllr(p), p.string(), cause) << name;
}

TEST(SphinxMllr, MissingOrMalformedTransformsAreRefusedWithTheirCause) {
  EXPECT_ERROR_CONTAINS(load_with_mllr("/nonexistent/acoustic.mllr"), "'/nonexistent/acoustic.mllr' not found");
  expect_refused("empty.mllr", "", "ends before the number of classes");
  expect_refused("text.mllr", "1\n3\n13\n1 0 zero", "line 4: 'zero' is not a finite number");
  expect_refused("nan.mllr", "1\n3\n13\nnan", "'nan' is not a finite number");
  std::string no_class = transform_text(1, 0);
  no_class[0] = '0';  // "1" -> "0" classes
  expect_refused("no_class.mllr", no_class, "number of classes 0 (1 to 256)");
  // Another model's layout: one 39-coefficient stream, or streams of 12.
  expect_refused("one_stream.mllr", transform_text(1, 0, 1, 39), "number of feature streams is 1");
  expect_refused("short_stream.mllr", transform_text(1, 0, 3, 12), "stream 0 length is 12");
  expect_refused("truncated.mllr", transform_text(1, 0, 3, 13, 5), "ends before the stream 2's transform (value 191 of 195)");
  expect_refused("trailing.mllr", transform_text(1, 0) + "7\n", "more numbers than the transform has");
  // PocketSphinx reads counts with %d ("13.0" would leave ".0" as the next value, every number
  // after it one place off) and values into floats (1e39 would become infinite there).
  std::string decimal_count = transform_text(1, 0);
  decimal_count.replace(decimal_count.find("\n13\n"), 4, "\n13.0\n");
  expect_refused("decimal_count.mllr", decimal_count, "stream 0 length '13.0' is not a whole number written in digits");
  std::string huge = transform_text(1, 0);
  huge.replace(huge.find("\n13\n") + 4, 1, "1e39");
  expect_refused("huge.mllr", huge, "'1e39' is not a finite number");
}

// A copy of the en-us model folder (links to its files) with one file missing or replaced.
fs::path model_copy(const std::string& name, const std::string& drop, const std::string& replacement = "") {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "sphinx_models" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(kAcousticModel)) {
    const std::string file = entry.path().filename().string();
    if (file == drop) {
      if (!replacement.empty()) std::ofstream(dir / file) << replacement;
      continue;
    }
    fs::create_symlink(fs::absolute(entry.path()), dir / file);
  }
  return dir;
}

void load_model(const fs::path& model) { SphinxDecoder d(SphinxModelPaths{model, AlignerOptions{}.dictionary, {}, {}}); }

// Some of PocketSphinx's model readers exit() the process on a missing or broken file: every
// file is checked before it reads them, and the error names the file.
TEST(SphinxModel, MissingOrBrokenModelFilesAreRefusedBeforePocketSphinxReadsThem) {
  EXPECT_NO_THROW(load_model(model_copy("complete", ""))) << "the copy itself loads";
  const fs::path no_variances = model_copy("no_variances", "variances");
  EXPECT_ERROR_CONTAINS(load_model(no_variances), (no_variances / "variances").string() + "' not found");
  const fs::path bad_tmat = model_copy("bad_tmat", "transition_matrices", "not a parameter file\n");
  EXPECT_ERROR_CONTAINS(load_model(bad_tmat), "transition_matrices' is not a Sphinx-III parameter file");
  const fs::path no_order = model_copy("no_order", "variances", "s3\nversion 1.0\nendhdr\nxxxx");
  EXPECT_ERROR_CONTAINS(load_model(no_order), "no byte-order word");
  const fs::path no_weights = model_copy("no_weights", "sendump");
  EXPECT_ERROR_CONTAINS(load_model(no_weights), "sendump");
  const fs::path no_noise = model_copy("no_noise", "noisedict");
  EXPECT_ERROR_CONTAINS(load_model(no_noise), "noisedict");
}

TEST(SphinxMllr, IdentityAlignsAsNoneAndARealTransformChangesTheFit) {
  EspeakOptions raw;
  raw.timing.closure_lead = 0.0;
  const SynthesizedSpeech s = EspeakSynthesizer(raw).synthesize("bin blue at f two now");
  const audio::Audio audio{s.audio, s.sample_rate};
  const auto align_with = [&](const fs::path& mllr) {
    AlignerOptions o;
    o.acoustic_mllr = mllr;
    return SpeechAligner(o).align(audio, "bin blue at f two now");
  };
  const SpeechAlignment none = align_with({});
  const SpeechAlignment identity = align_with(scratch_file("identity.mllr", transform_text(1.0, 0.0)));
  ASSERT_EQ(none.timing.phones.size(), identity.timing.phones.size());
  for (size_t i = 0; i < none.timing.phones.size(); ++i) {
    EXPECT_EQ(none.timing.phones[i].phone, identity.timing.phones[i].phone) << i;
    EXPECT_DOUBLE_EQ(none.timing.phones[i].start, identity.timing.phones[i].start) << i;
  }
  EXPECT_NEAR(none.score_gap, identity.score_gap, 1e-9);
  // Shifting every mean's c0 (log energy) by 3 and scaling the cepstra by 0.8 fits this speech
  // worse: the gap to free phone decoding moves by far more than rounding could.
  const SpeechAlignment shifted = align_with(scratch_file("shifted.mllr", transform_text(0.8, 3.0)));
  EXPECT_GT(std::abs(shifted.score_gap - none.score_gap), 1.0) << none.score_gap << " vs " << shifted.score_gap;
}

}  // namespace
}  // namespace likeness::speech
