#include "avatar/hmm/viterbi.h"

#include "avatar/common/error.h"
#include "avatar/hmm/gaussian.h"
#include "avatar/hmm/log_math.h"

namespace likeness::hmm {
namespace {

// Consecutive frames on one node become one state segment; consecutive segments of one model
// instance become one model segment.
Alignment segment(const Network& net, const std::vector<int>& path, double log_likelihood) {
  Alignment out;
  out.log_likelihood = log_likelihood;
  int current_instance = -1;
  for (int t = 0; t < static_cast<int>(path.size()); ++t) {
    const int node = path[t];
    const int instance = net.node_instance[node];
    if (instance != current_instance) {
      const ModelInstance& m = net.instances[instance];
      out.models.push_back({m.name, m.word, m.alternative, t, t, {}});
      current_instance = instance;
    }
    ModelSegment& model = out.models.back();
    model.end_frame = t + 1;
    if (model.states.empty() || t == 0 || path[t - 1] != node)
      model.states.push_back({net.node_position[node], net.node_state[node], t, t + 1});
    else
      model.states.back().end_frame = t + 1;
  }
  return out;
}

}  // namespace

std::optional<Alignment> viterbi_align(const ModelSet& set, const Network& net, const Eigen::MatrixXd& frames) {
  if (frames.cols() != set.dim)
    throw Error("alignment: frames have dimension " + std::to_string(frames.cols()) + ", the model set " +
                std::to_string(set.dim));
  const int count = static_cast<int>(frames.rows());
  const int nodes = net.node_count();
  if (count == 0 || count < net.min_frames) return std::nullopt;
  const NodeScores scores = score_nodes(set, net, frames);

  std::vector<double> score(nodes, kLogZero), previous(nodes, kLogZero);
  std::vector<int> back(static_cast<size_t>(count) * nodes, -1);
  for (int j = 0; j < nodes; ++j)
    if (net.log_entry[j] != kLogZero) score[j] = net.log_entry[j] + scores.at(0, j);
  for (int t = 1; t < count; ++t) {
    std::swap(score, previous);
    for (int j = 0; j < nodes; ++j) {
      double best = kLogZero;
      int from = -1;
      for (int k = net.in_begin[j]; k < net.in_begin[j + 1]; ++k) {
        const NetworkArc& arc = net.arcs[k];
        if (previous[arc.from] == kLogZero) continue;
        const double candidate = previous[arc.from] + arc.log_prob;
        if (candidate > best) best = candidate, from = arc.from;  // first best wins: deterministic
      }
      score[j] = from < 0 ? kLogZero : best + scores.at(t, j);
      back[static_cast<size_t>(t) * nodes + j] = from;
    }
  }
  double best = kLogZero;
  int last = -1;
  for (int j = 0; j < nodes; ++j) {
    if (score[j] == kLogZero || net.log_exit[j] == kLogZero) continue;
    if (score[j] + net.log_exit[j] > best) best = score[j] + net.log_exit[j], last = j;
  }
  if (last < 0) return std::nullopt;
  std::vector<int> path(count);
  path[count - 1] = last;
  for (int t = count - 1; t > 0; --t) path[t - 1] = back[static_cast<size_t>(t) * nodes + path[t]];
  return segment(net, path, best);
}

std::optional<Alignment> force_align(const ModelSet& set, const Eigen::MatrixXd& frames,
                                     std::span<const std::string> models) {
  return viterbi_align(set, chain_network(set, models), frames);
}

std::optional<PronunciationChoice> align_pronunciations(const ModelSet& set, const Eigen::MatrixXd& frames,
                                                        std::span<const WordAlternatives> words) {
  std::optional<Alignment> alignment = viterbi_align(set, word_network(set, words), frames);
  if (!alignment) return std::nullopt;
  PronunciationChoice choice;
  choice.chosen.assign(words.size(), -1);
  for (const ModelSegment& m : alignment->models) choice.chosen[m.word] = m.alternative;
  for (size_t w = 0; w < words.size(); ++w)
    for (const std::string& name : words[w].pronunciations[choice.chosen[w]]) choice.models.push_back(name);
  choice.alignment = std::move(*alignment);
  return choice;
}

}  // namespace likeness::hmm
