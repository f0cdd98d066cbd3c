#include "avatar/hmm/clustering.h"

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <utility>

#include "avatar/hmm/triphones.h"

namespace likeness::hmm {
namespace {

// Occupancy-weighted moments: enough to pool Gaussians exactly.
struct Moments {
  double occupancy = 0.0;
  Eigen::VectorXd sum, sum_squares;  // sum occ mu, sum occ (var + mu^2)

  explicit Moments(int dim) : sum(Eigen::VectorXd::Zero(dim)), sum_squares(Eigen::VectorXd::Zero(dim)) {}
  void add(const Moments& other) {
    occupancy += other.occupancy;
    sum += other.sum;
    sum_squares += other.sum_squares;
  }
  Eigen::VectorXd mean() const { return sum / occupancy; }
  Eigen::VectorXd variance(const Eigen::VectorXd& floor) const {
    const Eigen::VectorXd m = mean();
    return (sum_squares / occupancy - m.cwiseProduct(m)).cwiseMax(floor);
  }
  double log_likelihood(const Eigen::VectorXd& floor) const {
    if (occupancy <= 0.0) return 0.0;
    const double dim = static_cast<double>(sum.size());
    return -0.5 * occupancy * (dim * (1.0 + std::log(2.0 * std::numbers::pi)) + variance(floor).array().log().sum());
  }
};

struct Item {
  std::string hmm;  // triphone name
  TriphoneName parts;
  Moments moments;
};

struct Group {
  std::vector<Item> items;
  int transition = -1;
};

Moments pool(const std::vector<Item>& items, const std::vector<int>& members, int dim) {
  Moments m(dim);
  for (const int k : members) m.add(items[k].moments);
  return m;
}

// Grows one tree over `group`; returns its nodes and, per leaf node, the member items.
StateTree grow(const ModelSet& set, std::span<const Question> questions, const ClusterOptions& options,
               const Group& group, std::vector<std::vector<int>>& leaf_members, TreeSummary& summary) {
  const int dim = set.dim;
  const size_t count = group.items.size();
  // answers[q][k]: does item k answer question q with yes.
  std::vector<std::vector<char>> answers(questions.size(), std::vector<char>(count, 0));
  for (size_t q = 0; q < questions.size(); ++q)
    for (size_t k = 0; k < count; ++k)
      answers[q][k] = answers_yes(questions[q], context_phone(group.items[k].parts, questions[q].context)) ? 1 : 0;

  StateTree tree;
  tree.nodes.emplace_back();
  std::vector<std::vector<int>> members(1);
  for (size_t k = 0; k < count; ++k) members[0].push_back(static_cast<int>(k));
  leaf_members.assign(1, {});
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    const Moments parent = pool(group.items, members[node], dim);
    const double parent_ll = parent.log_likelihood(set.variance_floor);
    double best_gain = 0.0;
    int best_question = -1;
    for (size_t q = 0; q < questions.size(); ++q) {
      Moments yes(dim);
      for (const int k : members[node])
        if (answers[q][k]) yes.add(group.items[k].moments);
      Moments no = parent;
      no.occupancy -= yes.occupancy;
      no.sum -= yes.sum;
      no.sum_squares -= yes.sum_squares;
      if (yes.occupancy < options.min_occupancy || no.occupancy < options.min_occupancy) continue;
      if (yes.occupancy <= 0.0 || no.occupancy <= 0.0) continue;
      const double gain = yes.log_likelihood(set.variance_floor) + no.log_likelihood(set.variance_floor) - parent_ll;
      if (gain > best_gain) best_gain = gain, best_question = static_cast<int>(q);  // first best wins
    }
    if (best_question < 0 || best_gain < options.min_gain) {
      leaf_members.resize(tree.nodes.size());
      leaf_members[node] = members[node];
      continue;
    }
    if (node == 0) summary.root_question = questions[best_question].name;
    summary.gain += best_gain;
    const int yes_node = static_cast<int>(tree.nodes.size());
    tree.nodes[node].question = best_question;
    tree.nodes[node].yes = yes_node;
    tree.nodes[node].no = yes_node + 1;
    tree.nodes.emplace_back();
    tree.nodes.emplace_back();
    members.resize(tree.nodes.size());
    for (const int k : members[node]) members[answers[best_question][k] ? yes_node : yes_node + 1].push_back(k);
    members[node].clear();
    // The "no" child is pushed first so the "yes" side is grown first: node order is then the
    // reading order of the printed tree.
    stack.push_back(yes_node + 1);
    stack.push_back(yes_node);
  }
  leaf_members.resize(tree.nodes.size());
  return tree;
}

// Keeps only states some HMM or tree uses, in order of first use.
void drop_unused_states(ModelSet& set) {
  std::vector<int> remap(set.states.size(), -1);
  std::vector<State> kept;
  const auto keep = [&](int& s) {
    if (remap[s] < 0) remap[s] = static_cast<int>(kept.size()), kept.push_back(set.states[s]);
    s = remap[s];
  };
  for (auto& [name, model] : set.hmms)
    for (int& s : model.states) keep(s);
  for (StateTree& tree : set.trees)
    for (TreeNode& node : tree.nodes)
      if (node.question < 0) keep(node.state);
  set.states = std::move(kept);
}

}  // namespace

ClusterReport cluster_states(ModelSet& set, std::span<const Question> questions, const ClusterOptions& options) {
  ClusterReport report;
  report.states_before = static_cast<int>(set.states.size());
  // How many triphone slots share each state (1 unless the set is tied already).
  std::vector<int> sharing(set.states.size(), 0);
  std::map<std::pair<std::string, int>, Group> groups;
  for (const auto& [name, model] : set.hmms) {
    if (name.find_first_of("-+") == std::string::npos) continue;
    for (const int s : model.states) ++sharing[s];
  }
  for (const auto& [name, model] : set.hmms) {
    if (name.find_first_of("-+") == std::string::npos) continue;
    const TriphoneName parts = parse_triphone(name);
    for (int p = 0; p < set.emitting_count(model); ++p) {
      const State& state = set.states[model.states[p]];
      Item item{name, parts, Moments(set.dim)};
      item.moments.occupancy = state.occupancy / sharing[model.states[p]];
      item.moments.sum = item.moments.occupancy * state.mean;
      item.moments.sum_squares = item.moments.occupancy * (state.variance + state.mean.cwiseProduct(state.mean));
      Group& group = groups[{parts.centre, p}];
      // The centre's own matrix when the monophone exists (triphones are cloned tied to it).
      if (group.transition < 0) {
        const auto mono = set.hmms.find(parts.centre);
        group.transition = mono != set.hmms.end() ? mono->second.transition : model.transition;
      }
      group.items.push_back(std::move(item));
    }
  }

  set.questions.assign(questions.begin(), questions.end());
  set.trees.clear();
  for (const auto& [key, group] : groups) {
    TreeSummary summary;
    summary.centre = key.first;
    summary.position = key.second;
    summary.triphones = static_cast<int>(group.items.size());
    std::vector<std::vector<int>> leaf_members;
    StateTree tree = grow(set, questions, options, group, leaf_members, summary);
    tree.centre = key.first;
    tree.position = key.second;
    tree.transition = group.transition;
    for (size_t n = 0; n < tree.nodes.size(); ++n) {
      if (tree.nodes[n].question >= 0) continue;
      const Moments m = pool(group.items, leaf_members[n], set.dim);
      // A leaf that no frame reached keeps its first member's Gaussian.
      State tied = set.states[set.hmm(group.items[leaf_members[n][0]].hmm).states[key.second]];
      tied.occupancy = m.occupancy;
      if (m.occupancy > 0.0) tied.mean = m.mean(), tied.variance = m.variance(set.variance_floor);
      tree.nodes[n].state = static_cast<int>(set.states.size());
      set.states.push_back(std::move(tied));
      for (const int k : leaf_members[n]) set.hmms.find(group.items[k].hmm)->second.states[key.second] = tree.nodes[n].state;
      ++summary.leaves;
    }
    set.trees.push_back(std::move(tree));
    report.trees.push_back(std::move(summary));
  }
  drop_unused_states(set);
  report.states_after = static_cast<int>(set.states.size());
  return report;
}

std::string describe(const TreeSummary& tree) {
  std::ostringstream out;
  out.precision(6);
  out << "tree " << tree.centre << "[" << tree.position << "]: " << tree.triphones << " triphones -> " << tree.leaves
      << " leaves, gain " << tree.gain;
  if (!tree.root_question.empty()) out << ", root " << tree.root_question;
  return out.str();
}

}  // namespace likeness::hmm
