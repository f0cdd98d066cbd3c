#include "avatar/speech/sphinx_decoder.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <sstream>

#include "avatar/common/error.h"

extern "C" {
#include <pocketsphinx.h>
#include <sphinxbase/err.h>
#include <sphinxbase/fsg_model.h>
}

namespace likeness::speech {
namespace {

thread_local std::string t_last_error;

// sphinxbase's logger is process-wide: this one keeps ERROR and FATAL text (per thread, for
// the exception that follows) and drops the rest.
void log_callback(void*, err_lvl_t level, const char* format, ...) {
  if (level != ERR_ERROR && level != ERR_FATAL) return;
  char text[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  std::string line = text;
  while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
  if (!line.empty()) t_last_error = line;
}

void quiet_sphinx_log() {
  static std::once_flag once;
  std::call_once(once, [] {
    err_set_callback(log_callback, nullptr);
    err_set_logfp(nullptr);  // cmd_ln prints the whole configuration to the log file otherwise
  });
}

std::string with_sphinx_cause(const std::string& what) {
  return t_last_error.empty() ? what : what + " (PocketSphinx: " + t_last_error + ")";
}

constexpr double kPhoneLoopBeam = 1e-10;

void require_file(const std::filesystem::path& p, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(p, ec))
    throw Error("PocketSphinx " + std::string(what) + " '" + p.string() + "' not found (Debian package pocketsphinx-en-us)");
}

// The feature streams' lengths of an acoustic model, from the header of its Sphinx-III binary
// `means` file: "s3", "key value" lines, "endhdr", a byte-order word 0x11223344, then
// n_codebook, n_stream, n_density and one length per stream (32-bit, in the file's byte order).
std::vector<uint32_t> model_stream_lengths(const std::filesystem::path& means) {
  std::ifstream in(means, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](const std::string& why) {
    return Error("acoustic model means '" + means.string() + "': " + why);
  };
  const size_t end = bytes.find("endhdr\n");
  if (bytes.rfind("s3\n", 0) != 0 || end == std::string::npos) throw bad("not a Sphinx-III parameter file");
  size_t at = end + 7;
  bool swap = false;
  const auto word = [&]() {
    if (at + 4 > bytes.size()) throw bad("header cut short");
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    at += 4;
    return swap ? __builtin_bswap32(v) : v;
  };
  const uint32_t magic = word();
  if (magic != 0x11223344u) {
    if (__builtin_bswap32(magic) != 0x11223344u) throw bad("no byte-order word after the header");
    swap = true;
  }
  word();  // codebooks
  const uint32_t streams = word();
  word();  // densities
  if (streams == 0 || streams > 16) throw bad(std::to_string(streams) + " feature streams");
  std::vector<uint32_t> lengths;
  for (uint32_t i = 0; i < streams; ++i) lengths.push_back(word());
  return lengths;
}

// The start of a Sphinx-III binary parameter file: "s3", "key value" lines, "endhdr", then the
// byte-order word 0x11223344 in either order. PocketSphinx's readers of such files (gauden,
// tmat, mixture weights) call exit() on a bad header, so each is checked here first.
void check_s3_header(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error("PocketSphinx acoustic model file '" + p.string() + "' not found or not readable");
  std::string head(8192, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  const size_t end = head.find("endhdr\n");
  if (head.rfind("s3\n", 0) != 0 || end == std::string::npos || end + 11 > head.size())
    throw Error("PocketSphinx acoustic model file '" + p.string() + "' is not a Sphinx-III parameter file");
  uint32_t magic = 0;
  std::memcpy(&magic, head.data() + end + 7, 4);
  if (magic != 0x11223344u && __builtin_bswap32(magic) != 0x11223344u)
    throw Error("PocketSphinx acoustic model file '" + p.string() + "' has no byte-order word after its header");
}

// Every file ps_init reads from an acoustic model folder (-hmm), checked before it does: a
// missing or broken one makes some of PocketSphinx's readers exit() the process (an adapted
// copy given to `likeness eval --acoustic-model` is the case this guards).
void check_acoustic_model(const std::filesystem::path& dir) {
  require_file(dir / "mdef", "acoustic model");
  require_file(dir / "noisedict", "acoustic model");
  for (const char* name : {"means", "variances", "transition_matrices"}) check_s3_header(dir / name);
  std::error_code ec;
  if (std::filesystem::exists(dir / "mixture_weights", ec))
    check_s3_header(dir / "mixture_weights");
  else
    require_file(dir / "sendump", "acoustic model (or its mixture_weights)");
}

// PocketSphinx's MLLR reader (ps_mllr_read) checks only that numbers are there: a transform of
// another model's stream layout is applied out of bounds, and a huge count aborts inside its
// allocator (exit(), which no caller can catch). So the whole file is checked here first:
// n_class >= 1, the model's stream count, then per stream its length and, per class, the
// rotation A (length x length), the bias b and the variance scale h (length each), all finite,
// and nothing after.
void check_mllr_file(const std::filesystem::path& mllr, const std::filesystem::path& acoustic_model) {
  std::ifstream in(mllr);
  if (!in) throw Error("MLLR transform '" + mllr.string() + "' not found or not readable");
  const std::vector<uint32_t> lengths = model_stream_lengths(acoustic_model / "means");
  std::string line;
  int line_number = 0;
  std::istringstream words;
  const auto bad = [&](const std::string& why) {
    return Error("MLLR transform '" + mllr.string() + "' line " + std::to_string(line_number) + ": " + why);
  };
  // The next word, or nullopt at the end of the file.
  const auto next_token = [&]() -> std::optional<std::string> {
    std::string token;
    while (!(words >> token)) {
      if (!std::getline(in, line)) return std::nullopt;
      ++line_number;
      words.clear();
      words.str(line);
    }
    return token;
  };
  // PocketSphinx reads the values with %f into floats: a value beyond float's range would become
  // infinite there, so the range checked is float's.
  const auto next = [&]() -> std::optional<double> {
    const auto token = next_token();
    if (!token) return std::nullopt;
    char* stop = nullptr;
    const double v = std::strtod(token->c_str(), &stop);
    if (stop == token->c_str() || *stop != '\0' || !(std::abs(v) <= std::numeric_limits<float>::max()))
      throw bad("'" + *token + "' is not a finite number");
    return v;
  };
  const auto number = [&](const std::string& what) {
    const auto v = next();
    if (!v) throw bad("the file ends before the " + what);
    return *v;
  };
  // Counts are read with %d: "13.0" would be read as 13 and leave ".0" as the next value, every
  // number after it one place off. So a count must be written as digits alone.
  const auto integer = [&](const std::string& what) {
    const auto token = next_token();
    if (!token) throw bad("the file ends before the " + what);
    if (token->empty() || token->size() > 9 || token->find_first_not_of("0123456789") != std::string::npos)
      throw bad(what + " '" + *token + "' is not a whole number written in digits");
    return std::stod(*token);
  };
  const auto text = [](double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%g", v);
    return std::string(t);
  };
  const auto count = [&](const std::string& what, double expected) {
    const double v = integer(what);
    if (v != expected)
      throw bad(what + " is " + text(v) + ", the acoustic model '" + acoustic_model.string() + "' has " + text(expected));
  };
  const double classes = integer("number of classes");
  if (classes < 1 || classes > 256)
    throw bad("number of classes " + text(classes) + " (1 to 256)");
  count("number of feature streams", static_cast<double>(lengths.size()));
  for (size_t i = 0; i < lengths.size(); ++i) {
    const std::string stream = "stream " + std::to_string(i);
    count(stream + " length", lengths[i]);
    const size_t values = static_cast<size_t>(classes) * (lengths[i] * lengths[i] + 2 * lengths[i]);
    for (size_t k = 0; k < values; ++k) number(stream + "'s transform (value " + std::to_string(k + 1) + " of " + std::to_string(values) + ")");
  }
  if (next()) throw bad("more numbers than the transform has");
}

}  // namespace

std::string last_sphinx_error() { return t_last_error; }

SphinxDecoder::SphinxDecoder(const SphinxModelPaths& paths) {
  quiet_sphinx_log();
  // Checked here: for some broken model files sphinxbase calls exit() (E_FATAL), which no
  // caller could catch, so the cheap checks come first.
  check_acoustic_model(paths.acoustic_model);
  require_file(paths.dictionary, "dictionary");
  if (!paths.language_model.empty()) require_file(paths.language_model, "language model");
  if (!paths.mllr.empty()) check_mllr_file(paths.mllr, paths.acoustic_model);
  t_last_error.clear();
  const std::string hmm = paths.acoustic_model.string(), dict = paths.dictionary.string(),
                    lm = paths.language_model.string(), mllr = paths.mllr.string();
  // -remove_silence no: the voice-activity filter drops frames and shifts every time that
  // follows a removed stretch (seen: word times 0.6-0.8 s early on GRID).
  // The default beams stay: wider ones (1e-80, wbeam 1e-60) let the right transcript of some of
  // eSpeak's fast speech align, but also 37 of 40 other GRID clips' transcripts (17 of 40 with
  // the defaults), which the fit check then cannot tell apart.
  // No -dither: its random generator runs on across utterances, so the same audio aligned
  // twice came out different; decode() adds a fixed dither of its own instead.
  cmd_ln_t* config = paths.language_model.empty()
                         ? cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-dict", dict.c_str(),
                                       "-remove_silence", "no", "-samprate", "16000", nullptr)
                         : cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-dict", dict.c_str(), "-lm",
                                       lm.c_str(), "-remove_silence", "no", "-samprate", "16000", nullptr);
  if (!config) throw Error(with_sphinx_cause("PocketSphinx rejected its configuration"));
  // ps_init (its acoustic model) reads -mllr from the configuration and applies the transform.
  if (!mllr.empty()) cmd_ln_set_str_r(config, "-mllr", mllr.c_str());
  ps_ = ps_init(config);
  cmd_ln_free_r(config);  // the decoder holds its own reference
  if (!ps_)
    throw Error(with_sphinx_cause("PocketSphinx could not load the models in '" + hmm + "'" +
                                  (mllr.empty() ? std::string() : " with the MLLR transform '" + mllr + "'")));
  // With -lm the decoder starts with its language-model search selected; its name is kept.
  if (!paths.language_model.empty()) {
    const char* name = ps_get_search(ps_);
    if (name) language_model_search_ = name;
  }
}

SphinxDecoder::~SphinxDecoder() {
  if (ps_) ps_free(ps_);
}

std::optional<std::vector<std::string>> SphinxDecoder::pronunciation(const std::string& word) const {
  char* phones = ps_lookup_word(ps_, word.c_str());
  if (!phones) return std::nullopt;
  std::istringstream in(phones);
  std::free(phones);
  std::vector<std::string> out;
  std::string p;
  while (in >> p) out.push_back(p);
  return out;
}

void SphinxDecoder::add_word(const std::string& word, const std::vector<std::string>& phones) {
  std::string joined;
  for (const auto& p : phones) joined += (joined.empty() ? "" : " ") + p;
  t_last_error.clear();
  if (phones.empty() || ps_add_word(ps_, word.c_str(), joined.c_str(), TRUE) < 0)
    throw Error(with_sphinx_cause("PocketSphinx refused the word '" + word + "' pronounced '" + joined + "'"));
}

std::optional<SphinxResult> SphinxDecoder::recognise(std::span<const int16_t> samples) {
  if (language_model_search_.empty()) throw Error("this PocketSphinx decoder was built without a language model");
  if (ps_set_search(ps_, language_model_search_.c_str()) < 0) throw Error(with_sphinx_cause("PocketSphinx has no language-model search"));
  return decode(samples);
}

std::optional<SphinxResult> SphinxDecoder::phone_loop(const std::filesystem::path& phone_lm,
                                                     std::span<const int16_t> samples) {
  t_last_error.clear();
  if (!has_phone_loop_) {
    require_file(phone_lm, "phone language model");
    // The search reads these at its creation: context-independent phones and narrow beams make
    // the loop cheap (context-dependent with the default beams it ran at 1/20 real time).
    cmd_ln_t* config = ps_get_config(ps_);
    const double beam = cmd_ln_float_r(config, "-beam"), pbeam = cmd_ln_float_r(config, "-pbeam");
    const long ci = cmd_ln_int_r(config, "-allphone_ci");
    cmd_ln_set_int_r(config, "-allphone_ci", 1);
    cmd_ln_set_float_r(config, "-beam", kPhoneLoopBeam);
    cmd_ln_set_float_r(config, "-pbeam", kPhoneLoopBeam);
    const int rc = ps_set_allphone_file(ps_, "phones", phone_lm.c_str());
    cmd_ln_set_float_r(config, "-beam", beam);
    cmd_ln_set_float_r(config, "-pbeam", pbeam);
    cmd_ln_set_int_r(config, "-allphone_ci", ci);
    if (rc < 0)
      throw Error(with_sphinx_cause("PocketSphinx could not load the phone language model '" + phone_lm.string() + "'"));
    has_phone_loop_ = true;
  }
  if (ps_set_search(ps_, "phones") < 0) throw Error(with_sphinx_cause("PocketSphinx could not select the phone loop"));
  return decode(samples);
}

std::optional<SphinxResult> SphinxDecoder::align(const LinearGrammar& grammar, std::span<const int16_t> samples) {
  if (grammar.words.empty()) throw Error("forced alignment needs at least one word");
  t_last_error.clear();
  cmd_ln_t* config = ps_get_config(ps_);
  const auto lw = static_cast<float32>(cmd_ln_float32_r(config, "-lw"));
  const auto n = static_cast<int32>(grammar.words.size());
  fsg_model_t* fsg = fsg_model_init("align", ps_get_logmath(ps_), lw, n + 1);
  fsg->start_state = 0;
  fsg->final_state = n;
  for (int32 k = 0; k < n; ++k) {
    const int32 wid = fsg_model_word_add(fsg, grammar.words[static_cast<size_t>(k)].c_str());
    fsg_model_trans_add(fsg, k, k + 1, 0, wid);  // probability 1: the transcript is certain
  }
  // A grammar with silence words of its own gets none added by PocketSphinx.
  for (const auto& f : grammar.fillers) {
    if (f.state < 0 || f.state > n) throw Error("filler loop at state " + std::to_string(f.state) + " outside the grammar");
    fsg_model_add_silence(fsg, f.word.c_str(), f.state, static_cast<float32>(f.probability));
  }
  const int rc = ps_set_fsg(ps_, "align", fsg);
  fsg_model_free(fsg);  // the search keeps its own reference
  if (rc < 0) throw Error(with_sphinx_cause("PocketSphinx could not build the alignment grammar"));
  if (ps_set_search(ps_, "align") < 0) throw Error(with_sphinx_cause("PocketSphinx could not select the alignment grammar"));
  return decode(samples);
}

std::optional<SphinxResult> SphinxDecoder::decode(std::span<const int16_t> input) {
  // Digital silence (exact zeros, as eSpeak pads its audio) has no log spectrum: without dither
  // no alignment of eSpeak's speech was found at all. The same +-1 sample noise every call
  // keeps results repeatable.
  std::vector<int16_t> samples(input.begin(), input.end());
  uint32_t state = 0x9E3779B9u;
  for (int16_t& s : samples) {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    const int noise = static_cast<int>(state % 3) - 1;
    s = static_cast<int16_t>(std::clamp(s + noise, -32768, 32767));
  }
  if (ps_start_utt(ps_) < 0) throw Error(with_sphinx_cause("PocketSphinx could not start an utterance"));
  const int frames = ps_process_raw(ps_, samples.data(), samples.size(), FALSE, TRUE);
  if (ps_end_utt(ps_) < 0 || frames < 0) throw Error(with_sphinx_cause("PocketSphinx failed while decoding"));
  int32 score = 0;
  const char* hyp = ps_get_hyp(ps_, &score);
  if (!hyp) return std::nullopt;
  SphinxResult result;
  result.hypothesis = hyp;
  result.frames = ps_get_n_frames(ps_);
  for (ps_seg_t* seg = ps_seg_iter(ps_); seg; seg = ps_seg_next(seg)) {
    SphinxSegment s;
    s.word = ps_seg_word(seg);
    ps_seg_frames(seg, &s.first_frame, &s.last_frame);
    int32 lscr = 0, lback = 0;
    ps_seg_prob(seg, &s.acoustic_score, &lscr, &lback);
    result.segments.push_back(std::move(s));
  }
  return result;
}

}  // namespace likeness::speech
