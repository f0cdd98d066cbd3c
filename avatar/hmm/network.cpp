#include "avatar/hmm/network.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "avatar/common/error.h"
#include "avatar/hmm/log_math.h"

namespace likeness::hmm {
namespace {

struct Plan {
  std::vector<ModelInstance> instances;
  std::vector<std::vector<int>> successors;
  std::vector<bool> initial, final;
};

int append_instance(Plan& plan, const ModelSet& set, const std::string& name, int word, int alternative) {
  const Hmm& model = set.hmm(name);
  ModelInstance instance;
  instance.name = name;
  instance.transition = model.transition;
  instance.node_count = set.emitting_count(model);
  instance.word = word;
  instance.alternative = alternative;
  plan.instances.push_back(std::move(instance));
  plan.successors.emplace_back();
  plan.initial.push_back(false);
  plan.final.push_back(false);
  return static_cast<int>(plan.instances.size()) - 1;
}

Network build(const ModelSet& set, Plan plan) {
  Network net;
  for (ModelInstance& instance : plan.instances) {
    instance.first_node = net.node_count();
    const Hmm& model = set.hmm(instance.name);
    for (int i = 0; i < instance.node_count; ++i) {
      net.node_state.push_back(model.states[i]);
      net.node_instance.push_back(static_cast<int>(&instance - plan.instances.data()));
      net.node_position.push_back(i);
    }
  }
  const int nodes = net.node_count();
  net.log_entry.assign(nodes, kLogZero);
  net.log_exit.assign(nodes, kLogZero);
  net.entry_cell.assign(nodes, {});
  net.exit_cell.assign(nodes, {});

  for (size_t m = 0; m < plan.instances.size(); ++m) {
    const ModelInstance& from = plan.instances[m];
    const Eigen::MatrixXd& a = set.transitions[from.transition];
    const int n = from.node_count;
    for (int i = 1; i <= n; ++i) {
      const int node = from.first_node + i - 1;
      net.entry_cell[node] = {from.transition, 0, i};
      net.exit_cell[node] = {from.transition, i, n + 1};
      if (plan.initial[m]) net.log_entry[node] = safe_log(a(0, i));
      if (plan.final[m]) net.log_exit[node] = safe_log(a(i, n + 1));
      for (int j = 1; j <= n; ++j)
        if (a(i, j) > 0.0)
          net.arcs.push_back({node, from.first_node + j - 1, std::log(a(i, j)), {from.transition, i, j}, {}});
      if (a(i, n + 1) <= 0.0) continue;
      for (const int next : plan.successors[m]) {
        const ModelInstance& to = plan.instances[next];
        const Eigen::MatrixXd& b = set.transitions[to.transition];
        for (int j = 1; j <= to.node_count; ++j)
          if (b(0, j) > 0.0)
            net.arcs.push_back({node, to.first_node + j - 1, std::log(a(i, n + 1)) + std::log(b(0, j)),
                                {from.transition, i, n + 1}, {to.transition, 0, j}});
      }
    }
  }
  std::stable_sort(net.arcs.begin(), net.arcs.end(),
                   [](const NetworkArc& x, const NetworkArc& y) { return x.to < y.to; });
  net.in_begin.assign(nodes + 1, 0);
  net.out_begin.assign(nodes + 1, 0);
  for (const NetworkArc& arc : net.arcs) ++net.in_begin[arc.to + 1], ++net.out_begin[arc.from + 1];
  std::partial_sum(net.in_begin.begin(), net.in_begin.end(), net.in_begin.begin());
  std::partial_sum(net.out_begin.begin(), net.out_begin.end(), net.out_begin.begin());
  net.out_arcs.assign(net.arcs.size(), 0);
  std::vector<int> fill(net.out_begin.begin(), net.out_begin.end() - 1);
  for (size_t k = 0; k < net.arcs.size(); ++k) net.out_arcs[fill[net.arcs[k].from]++] = static_cast<int>(k);

  // Instances are in topological order (successors come later), so one sweep finds the shortest
  // emitting path.
  constexpr int kNone = std::numeric_limits<int>::max();
  std::vector<int> best(plan.instances.size(), kNone);
  net.min_frames = kNone;
  for (size_t m = 0; m < plan.instances.size(); ++m) {
    if (plan.initial[m]) best[m] = std::min(best[m], min_frames(set.transitions[plan.instances[m].transition]));
    if (best[m] == kNone) continue;
    if (plan.final[m]) net.min_frames = std::min(net.min_frames, best[m]);
    for (const int next : plan.successors[m])
      best[next] = std::min(best[next], best[m] + min_frames(set.transitions[plan.instances[next].transition]));
  }
  net.instances = std::move(plan.instances);
  return net;
}

}  // namespace

Network chain_network(const ModelSet& set, std::span<const std::string> models) {
  if (models.empty()) throw Error("an utterance needs at least one model");
  Plan plan;
  for (size_t k = 0; k < models.size(); ++k) {
    const int m = append_instance(plan, set, models[k], 0, 0);
    if (k > 0) plan.successors[m - 1].push_back(m);
  }
  plan.initial.front() = true;
  plan.final.back() = true;
  return build(set, std::move(plan));
}

Network word_network(const ModelSet& set, std::span<const WordAlternatives> words) {
  if (words.empty()) throw Error("a word network needs at least one word");
  Plan plan;
  std::vector<int> previous_last;  // last instances of the previous word's alternatives
  for (size_t w = 0; w < words.size(); ++w) {
    const WordAlternatives& word = words[w];
    if (word.pronunciations.empty()) throw Error("word '" + word.word + "' has no pronunciation");
    std::vector<int> last;
    for (size_t a = 0; a < word.pronunciations.size(); ++a) {
      const auto& models = word.pronunciations[a];
      if (models.empty())
        throw Error("word '" + word.word + "' has an empty pronunciation (use a SIL alternative instead)");
      for (size_t k = 0; k < models.size(); ++k) {
        const int m = append_instance(plan, set, models[k], static_cast<int>(w), static_cast<int>(a));
        if (k == 0) {
          if (w == 0) plan.initial[m] = true;
          for (const int p : previous_last) plan.successors[p].push_back(m);
        } else {
          plan.successors[m - 1].push_back(m);
        }
      }
      last.push_back(static_cast<int>(plan.instances.size()) - 1);
    }
    previous_last = std::move(last);
  }
  for (const int m : previous_last) plan.final[m] = true;
  return build(set, std::move(plan));
}

}  // namespace likeness::hmm
