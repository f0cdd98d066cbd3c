#include "avatar/train/boundary_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "avatar/common/error.h"
#include "avatar/common/order_statistics.h"

namespace likeness::train {
namespace {

std::string describe(const char* what, const BoundaryErrors& before, const BoundaryErrors& after) {
  char line[200];
  std::snprintf(line, sizeof line, "%s: word boundaries median / p90 %.0f / %.0f ms -> %.0f / %.0f ms (%zu)", what,
                before.median_ms, before.p90_ms, after.median_ms, after.p90_ms, after.boundaries);
  return line;
}

}  // namespace

BoundaryErrors boundary_errors(const std::vector<std::vector<speech::TimeSpan>>& aligned,
                               const std::vector<std::vector<speech::TimeSpan>>& truth) {
  std::vector<double> errors;
  for (size_t c = 0; c < aligned.size() && c < truth.size(); ++c) {
    if (aligned[c].size() != truth[c].size()) continue;
    for (size_t k = 0; k < aligned[c].size(); ++k) {
      errors.push_back(1000.0 * std::abs(aligned[c][k].start - truth[c][k].start));
      errors.push_back(1000.0 * std::abs(aligned[c][k].end - truth[c][k].end));
    }
  }
  BoundaryErrors out;
  out.boundaries = errors.size();
  if (errors.empty()) return out;
  out.median_ms = median(errors);  // as the eval summary counts them
  out.p90_ms = percentile(errors, 90.0);
  return out;
}

std::vector<speech::TimeSpan> spoken_spans(const std::vector<capture::AlignedWord>& words) {
  std::vector<speech::TimeSpan> out;
  for (const auto& w : words)
    if (!w.is_silence()) out.push_back({w.start_seconds(), w.end_seconds()});
  return out;
}

speech::BoundaryCorrections correct_boundaries(std::vector<HmmClip>& clips,
                                               const std::map<std::string, AlignedPhones>& phones,
                                               const HmmStageOptions& split,
                                               const std::function<void(const std::string&)>& log) {
  std::vector<speech::BoundaryExample> examples;
  std::vector<size_t> with_words;
  size_t without_words = 0;
  for (size_t i = 0; i < clips.size(); ++i) {
    const auto p = phones.find(clips[i].id);
    if (p == phones.end() || !clips[i].phones) continue;
    if (p->second.words.empty()) {
      ++without_words;
      continue;
    }
    with_words.push_back(i);
    if (!is_dev_clip(split, i)) examples.push_back({p->second.timing, p->second.words, spoken_spans(clips[i].words)});
  }
  int skipped = 0;
  const speech::BoundaryCorrections corrections = speech::BoundaryCorrections::fit(examples, &skipped);

  std::vector<std::vector<speech::TimeSpan>> before[2], after[2], truth[2];  // [dev]
  for (size_t i : with_words) {
    const AlignedPhones& aligned = phones.at(clips[i].id);
    speech::PhoneTiming timing = aligned.timing;
    std::vector<speech::TimeSpan> words = aligned.words;
    try {
      corrections.apply(timing, words);
    } catch (const Error& e) {  // words off the phone boundaries: the clip keeps its phones
      log("warning: " + clips[i].id + ": boundary corrections not applied: " + e.what());
      continue;
    }
    const int dev = is_dev_clip(split, i) ? 1 : 0;
    before[dev].push_back(aligned.words);
    after[dev].push_back(words);
    truth[dev].push_back(spoken_spans(clips[i].words));
    clips[i].phones = std::move(timing);
  }
  log("boundaries: " + std::to_string(corrections.size()) + " corrections from " + std::to_string(examples.size()) +
      " training clips (" + std::to_string(skipped) + " with another word count or words off the phone boundaries left out)");
  if (without_words > 0)
    log("warning: boundaries: " + std::to_string(without_words) +
        " clips' phone files have no words (version 1): trained on uncorrected phones; run the phones stage to realign them");
  log(describe("boundaries, training clips", boundary_errors(before[0], truth[0]), boundary_errors(after[0], truth[0])));
  if (!truth[1].empty())
    log(describe("boundaries, dev clips", boundary_errors(before[1], truth[1]), boundary_errors(after[1], truth[1])));
  return corrections;
}

}  // namespace likeness::train
