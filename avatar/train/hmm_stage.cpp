#include "avatar/train/hmm_stage.h"

#include <cstdio>
#include <set>
#include <span>

#include "avatar/common/error.h"
#include "avatar/hmm/baum_welch.h"
#include "avatar/hmm/clustering.h"
#include "avatar/hmm/deltas.h"
#include "avatar/hmm/flat_start.h"
#include "avatar/hmm/questions.h"
#include "avatar/hmm/tree_lookup.h"
#include "avatar/hmm/triphones.h"
#include "avatar/hmm/uniform_alignment.h"
#include "avatar/hmm/viterbi.h"
#include "avatar/speech/phone_set.h"
#include "avatar/train/hmm_segments.h"

namespace likeness::train {
namespace {

constexpr const char* kSil = "SIL";

// Per word, the paper's two dictionary instances: the pronunciation as is, and ending in SIL.
// Every pronunciation the lexicon lists is kept (so forced alignment can also choose among them).
std::vector<hmm::WordAlternatives> word_alternatives(const std::vector<std::string>& words,
                                                     const speech::Lexicon& lexicon) {
  std::vector<hmm::WordAlternatives> out;
  for (const auto& w : words) {
    hmm::WordAlternatives alt;
    alt.word = w;
    for (const auto& p : lexicon.lookup(w)) {
      alt.pronunciations.push_back(p.units);
      alt.pronunciations.push_back(p.units);
      alt.pronunciations.back().push_back(kSil);
    }
    out.push_back(std::move(alt));
  }
  return out;
}

double dev_log_likelihood(const hmm::ModelSet& set, const std::vector<hmm::Utterance>& dev, int threads) {
  if (dev.empty()) return 0.0;
  const hmm::Accumulators acc = hmm::accumulate_utterances(set, dev, threads);
  return acc.frames > 0 ? acc.log_likelihood / double(acc.frames) : 0.0;
}

}  // namespace

Eigen::MatrixXd hmm_features(const Eigen::MatrixXd& alphas) {
  return hmm::append_deltas(alphas);
}

namespace {

// One re-estimation pass after another (Baum-Welch, or the fixed uniform state alignment), each
// logged and kept in the result.
class PassRunner {
 public:
  // `uniform`: the fixed uniform state alignment, for one-model utterances (phone segments) only.
  PassRunner(HmmStageResult& result, const HmmStageOptions& options, bool uniform,
             const std::function<void(const std::string&)>& log)
      : result_(result), log_(log) {
    bw_.threads = options.threads;
    uniform_ = uniform;
  }
  void operator()(hmm::ModelSet& models, std::span<const hmm::Utterance> data, int passes, const std::string& step) const {
    for (int p = 1; p <= passes; ++p) {
      const hmm::PassReport r = uniform_ ? hmm::reestimate_uniform(models, data, bw_.update) : hmm::reestimate(models, data, bw_);
      PassLog entry{step + " " + std::to_string(p) + "/" + std::to_string(passes), r.log_likelihood_per_frame,
                    r.utterances_used, int(r.skipped.size())};
      result_.passes.push_back(entry);
      char line[200];
      std::snprintf(line, sizeof line, "hmm: %-16s log-likelihood per frame %.4f (%d utterances, %d skipped)",
                    entry.step.c_str(), entry.log_likelihood_per_frame, entry.utterances, entry.skipped);
      log_(line);
    }
  }

 private:
  HmmStageResult& result_;
  hmm::BaumWelchOptions bw_;
  bool uniform_ = false;
  const std::function<void(const std::string&)>& log_;
};

// From trained monophones (result.monophones) to the tied-state set: triphones cloned for every
// context in `train` (utterances already named by triphone), re-estimated, clustered by the
// trees, re-estimated tied; `dev` is scored by both sets. `evidence` scales the tree thresholds
// to frames that carry less than one video frame's evidence each (upsampled features).
void train_tied_states(HmmStageResult& result, std::vector<hmm::Utterance>& train, const std::vector<hmm::Utterance>& dev_mono,
                       const std::vector<hmm::Utterance>& dev, double evidence, const HmmStageOptions& options,
                       const PassRunner& run, const std::function<void(const std::string&)>& log) {
  result.dev_monophone_ll = dev_log_likelihood(result.monophones, dev_mono, options.threads);
  hmm::ModelSet tri = result.monophones;
  std::vector<std::vector<std::string>> transcriptions;
  for (const auto& u : train) transcriptions.push_back(u.models);
  result.triphones_seen = hmm::clone_triphones(tri, transcriptions);
  log("hmm: " + std::to_string(result.triphones_seen) + " triphones cloned");
  run(tri, train, options.triphone_passes, "triphone");
  hmm::ClusterOptions cluster;
  cluster.min_gain = options.tree_min_gain * evidence;
  cluster.min_occupancy = options.tree_min_occupancy * evidence;
  const hmm::ClusterReport clustered =
      hmm::cluster_states(tri, hmm::default_english_questions(options.context_width), cluster);
  result.states_before_tying = clustered.states_before;
  result.tied_states = clustered.states_after;
  result.trees = int(clustered.trees.size());
  for (const auto& t : clustered.trees) result.tree_lines.push_back(hmm::describe(t));
  result.tree_summaries = clustered.trees;
  log("hmm: " + std::to_string(clustered.trees.size()) + " trees, states " + std::to_string(clustered.states_before) +
      " -> " + std::to_string(clustered.states_after));
  run(tri, train, options.tied_passes, "tied");

  // Dev triphones unseen in training have no HMM: a scoring copy gets them from the trees.
  hmm::ModelSet scoring = tri;
  for (const auto& u : dev)
    for (const auto& m : u.models)
      if (!scoring.hmms.count(m)) {
        const hmm::ResolvedModel r = hmm::resolve_model(tri, m);
        scoring.hmms[m] = hmm::Hmm{r.states, r.transition};
      }
  result.dev_tied_ll = dev_log_likelihood(scoring, dev, options.threads);
  char line[160];
  std::snprintf(line, sizeof line, "hmm: dev log-likelihood per frame: monophone %.4f, tied-state %.4f",
                result.dev_monophone_ll, result.dev_tied_ll);
  log(line);
  result.tied = std::move(tri);
}

// Training inside the acoustic phone segments (hmm_segments.h).
HmmStageResult run_segmented(const std::vector<HmmClip>& clips, const HmmStageOptions& options,
                             const std::function<void(const std::string&)>& log) {
  if (options.upsample < 1 || options.segment_states < 1 || options.silence_states < 1) throw Error("hmm stage: upsampling and states must be >= 1");
  HmmStageResult result;
  const double fps = 25.0 * options.upsample;
  std::vector<hmm::Utterance> train_mono, train_tri, dev_mono, dev_tri;
  for (size_t i = 0; i < clips.size(); ++i) {
    if (!clips[i].phones) {
      ++result.clips_without_phones;
      continue;
    }
    const speech::PhoneTiming& timing = *clips[i].phones;
    std::vector<std::string> units;
    for (const auto& p : timing.phones) units.push_back(speech::unit_name(p.phone, p.stress));
    const std::vector<std::string> triphones =
        hmm::triphone_transcription(units, hmm::default_context_free(), options.context_width);
    // Deltas over the whole clip, so a segment's first and last frames see their neighbours.
    const Eigen::MatrixXd features = hmm_features(upsample_frames(clips[i].alphas, options.upsample));
    auto mono = phone_segments(clips[i].id, features, fps, timing, units);
    auto tri = phone_segments(clips[i].id, features, fps, timing, triphones);
    const bool dev = is_dev_clip(options, i);
    if (dev) result.dev_ids.push_back(clips[i].id);
    ++(dev ? result.dev_clips : result.train_clips);
    auto& to_mono = dev ? dev_mono : train_mono;
    auto& to_tri = dev ? dev_tri : train_tri;
    for (auto& u : mono) to_mono.push_back(std::move(u));
    for (auto& u : tri) to_tri.push_back(std::move(u));
  }
  if (train_mono.empty()) throw Error("hmm stage: no clip with phone times");

  hmm::ModelSet& set = result.monophones;
  set.dim = int(train_mono.front().observations.cols());
  set.feature_fps = fps;
  std::set<std::string> units;
  for (const auto& u : train_mono) units.insert(u.models.front());
  for (const auto& unit : units)
    hmm::add_model(set, unit, hmm::left_to_right_transitions(unit == kSil ? options.silence_states : options.segment_states));
  hmm::flat_start(set, train_mono);
  log("hmm: " + std::to_string(units.size()) + " monophones, " + std::to_string(result.train_clips) + " training / " +
      std::to_string(result.dev_clips) + " dev clips (" + std::to_string(train_mono.size()) + " phone segments at " +
      std::to_string(int(fps)) + " fps), " + std::to_string(result.clips_without_phones) +
      " clips without phone times left out, " + std::to_string(set.dim) + " dimensions");
  const PassRunner run(result, options, options.uniform_states, log);
  run(set, train_mono, options.monophone_passes + options.realigned_passes, "monophone");
  train_tied_states(result, train_tri, dev_mono, dev_tri, double(options.upsample), options, run, log);
  return result;
}

}  // namespace

HmmStageResult run_hmm_stage(const std::vector<HmmClip>& clips, const speech::Lexicon& lexicon,
                             const HmmStageOptions& options, const std::function<void(const std::string&)>& log) {
  for (const auto& c : clips)
    if (c.phones) return run_segmented(clips, options, log);
  HmmStageResult result;
  // Utterances: first pronunciation of each word, SIL only at the ends (paper, first passes).
  std::vector<hmm::Utterance> train, dev;
  std::vector<std::vector<hmm::WordAlternatives>> train_words, dev_words;
  for (size_t i = 0; i < clips.size(); ++i) {
    const auto words = capture::spoken_words(clips[i].words);
    bool known = !words.empty();
    for (const auto& w : words) known = known && !lexicon.lookup(w).empty();
    if (!known) {
      ++result.unknown_word_clips;
      log("warning: " + clips[i].id + ": a word is not in the dictionary; clip skipped");
      continue;
    }
    hmm::Utterance u;
    u.id = clips[i].id;
    u.observations = hmm_features(clips[i].alphas);
    u.models.push_back(kSil);
    for (const auto& w : words)
      for (const auto& unit : lexicon.lookup(w).front().units) u.models.push_back(unit);
    u.models.push_back(kSil);
    const bool is_dev = is_dev_clip(options, i);
    if (is_dev) result.dev_ids.push_back(u.id);
    (is_dev ? dev : train).push_back(std::move(u));
    (is_dev ? dev_words : train_words).push_back(word_alternatives(words, lexicon));
  }
  result.train_clips = int(train.size());
  result.dev_clips = int(dev.size());
  if (train.empty()) throw Error("hmm stage: no clip with a known transcription");

  // Monophones for every unit the transcriptions use.
  hmm::ModelSet& set = result.monophones;
  set.dim = int(train.front().observations.cols());
  std::set<std::string> units;
  for (const auto& u : train)
    for (const auto& m : u.models) units.insert(m);
  for (const auto& unit : units) hmm::add_model(set, unit, hmm::left_to_right_transitions(unit == kSil ? 3 : 2));
  hmm::flat_start(set, train);
  log("hmm: " + std::to_string(units.size()) + " monophones, " + std::to_string(train.size()) + " training / " +
      std::to_string(dev.size()) + " dev utterances, " + std::to_string(set.dim) + " dimensions");
  // Whole utterances of many models: Baum-Welch whatever uniform_states says.
  const PassRunner run(result, options, false, log);
  run(set, train, options.monophone_passes, "monophone");

  // Forced alignment picks each utterance's pronunciations (with or without SIL after a word).
  for (size_t i = 0; i < train.size(); ++i) {
    std::vector<hmm::WordAlternatives> words = train_words[i];
    words.insert(words.begin(), hmm::WordAlternatives{kSil, {{kSil}}});
    words.push_back(hmm::WordAlternatives{kSil, {{kSil}}});
    const auto choice = hmm::align_pronunciations(set, train[i].observations, words);
    if (!choice) continue;  // keeps its first transcription
    const size_t before = train[i].models.size();
    train[i].models = choice->models;
    if (train[i].models.size() > before) ++result.realigned_with_sil;
  }
  log("hmm: forced alignment chose an inter-word SIL in " + std::to_string(result.realigned_with_sil) + " of " +
      std::to_string(train.size()) + " utterances");
  run(set, train, options.realigned_passes, "monophone+align");

  // Triphones, cloned from the monophones; then tied by the trees.
  std::vector<hmm::Utterance> dev_tri = dev;
  for (auto& u : train) u.models = hmm::triphone_transcription(u.models, hmm::default_context_free(), options.context_width);
  for (auto& u : dev_tri) u.models = hmm::triphone_transcription(u.models, hmm::default_context_free(), options.context_width);
  train_tied_states(result, train, dev, dev_tri, 1.0, options, run, log);
  return result;
}

bool is_dev_clip(const HmmStageOptions& options, size_t index) {
  return options.dev_every > 0 && int(index) % options.dev_every == options.dev_every - 1;
}

}  // namespace likeness::train
