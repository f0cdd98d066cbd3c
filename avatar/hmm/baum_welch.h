#pragma once
// Embedded re-estimation (paper, section 3.2; HTK's HERest): each utterance's HMM is the
// concatenation of its transcription's models, forward-backward runs over it, and the statistics
// of all utterances update every model at once. No phone boundaries are needed.
//
// Utterances shorter than their chain's minimum length (network.h) or with zero likelihood are
// skipped and listed in the report, not fatal. Work is split over std::threads in a fixed number
// of chunks of consecutive utterances whose accumulators are added in chunk order, so the result
// is the same bit for bit for any thread count.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "avatar/hmm/accumulators.h"

namespace likeness::hmm {

struct BaumWelchOptions {
  int threads = 2;
  UpdateOptions update;
};

struct PassReport {
  double total_log_likelihood = 0.0;      // over aligned utterances, under the model before update
  double log_likelihood_per_frame = 0.0;  // total / aligned frames
  int utterances_used = 0;
  long long frames_used = 0;
  std::vector<std::string> skipped;       // ids, in input order
};

// Statistics of all utterances under the current model, without updating it. Throws
// likeness::Error naming the utterance when its dimension differs from the set's or its
// transcription names an unknown model.
Accumulators accumulate_utterances(const ModelSet& set, std::span<const Utterance> utterances, int threads);

// A pass's report from its statistics (taken before the update).
PassReport pass_report(const Accumulators& acc);

// One pass: accumulate, then update the model. Per-state occupancies are kept in the set.
PassReport reestimate(ModelSet& set, std::span<const Utterance> utterances, const BaumWelchOptions& options = {});

// `passes` passes; each report is also written to `log` (when given) as one line, e.g.
// "pass 3/6: log-likelihood per frame -21.3045 (total -1437553, 900 utterances, 67500 frames,
// 0 skipped)". The likelihood of pass k is the model's after k-1 updates, so the sequence must not
// decrease (the EM guarantee; a decrease is a bug worth a look).
std::vector<PassReport> train(ModelSet& set, std::span<const Utterance> utterances, int passes,
                              const BaumWelchOptions& options = {},
                              const std::function<void(const std::string&)>& log = {});

std::string describe(const PassReport& report);

}  // namespace likeness::hmm
