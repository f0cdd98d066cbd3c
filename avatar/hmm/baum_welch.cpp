#include "avatar/hmm/baum_welch.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <sstream>
#include <thread>

#include "avatar/common/error.h"

namespace likeness::hmm {
namespace {

// Fixed, not per thread, so the summation order (and the result) does not depend on threads.
constexpr size_t kChunks = 8;

void check_utterances(const ModelSet& set, std::span<const Utterance> utterances) {
  for (const Utterance& u : utterances) {
    if (u.observations.cols() != set.dim)
      throw Error("utterance '" + u.id + "' has dimension " + std::to_string(u.observations.cols()) +
                  ", the model set " + std::to_string(set.dim));
    if (u.models.empty()) throw Error("utterance '" + u.id + "' has an empty transcription");
    for (const std::string& name : u.models)
      if (set.hmms.find(name) == set.hmms.end())
        throw Error("utterance '" + u.id + "': no HMM named '" + name + "' in the model set");
  }
}

void accumulate_one(const ModelSet& set, const Utterance& u, Accumulators& acc) {
  const Network net = chain_network(set, u.models);
  if (u.observations.rows() < net.min_frames) {
    acc.skipped.push_back(u.id);
    return;
  }
  const NodeScores scores = score_nodes(set, net, u.observations);
  const ForwardBackward fb = forward_backward(net, scores);
  if (!fb.aligned()) {
    acc.skipped.push_back(u.id);
    return;
  }
  accumulate(net, scores, fb, u.observations, acc);
}

}  // namespace

Accumulators accumulate_utterances(const ModelSet& set, std::span<const Utterance> utterances, int threads) {
  check_utterances(set, utterances);
  const size_t chunks = std::max<size_t>(1, std::min(kChunks, utterances.size()));
  std::vector<Accumulators> partial(chunks, Accumulators(set));
  std::vector<std::exception_ptr> errors(chunks);
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t c = next++; c < chunks; c = next++) {
      const size_t begin = utterances.size() * c / chunks, end = utterances.size() * (c + 1) / chunks;
      try {
        for (size_t k = begin; k < end; ++k) accumulate_one(set, utterances[k], partial[c]);
      } catch (...) {
        errors[c] = std::current_exception();
      }
    }
  };
  const size_t workers = std::clamp<size_t>(static_cast<size_t>(std::max(threads, 1)), 1, chunks);
  std::vector<std::thread> pool;
  for (size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  Accumulators total(set);
  for (const Accumulators& p : partial) total.add(p);
  return total;
}

PassReport reestimate(ModelSet& set, std::span<const Utterance> utterances, const BaumWelchOptions& options) {
  const Accumulators acc = accumulate_utterances(set, utterances, options.threads);
  update_model(set, acc, options.update);
  return pass_report(acc);
}

PassReport pass_report(const Accumulators& acc) {
  PassReport report;
  report.total_log_likelihood = acc.log_likelihood;
  report.frames_used = acc.frames;
  report.utterances_used = acc.utterances;
  report.log_likelihood_per_frame = acc.frames > 0 ? acc.log_likelihood / static_cast<double>(acc.frames) : 0.0;
  report.skipped = acc.skipped;
  return report;
}

std::string describe(const PassReport& report) {
  std::ostringstream out;
  out.precision(6);
  out << "log-likelihood per frame " << report.log_likelihood_per_frame << " (total " << report.total_log_likelihood
      << ", " << report.utterances_used << " utterances, " << report.frames_used << " frames, "
      << report.skipped.size() << " skipped)";
  return out.str();
}

std::vector<PassReport> train(ModelSet& set, std::span<const Utterance> utterances, int passes,
                              const BaumWelchOptions& options, const std::function<void(const std::string&)>& log) {
  std::vector<PassReport> reports;
  for (int pass = 1; pass <= passes; ++pass) {
    reports.push_back(reestimate(set, utterances, options));
    if (log) log("pass " + std::to_string(pass) + "/" + std::to_string(passes) + ": " + describe(reports.back()));
  }
  return reports;
}

}  // namespace likeness::hmm
