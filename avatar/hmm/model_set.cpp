#include "avatar/hmm/model_set.h"

#include <cmath>
#include <deque>
#include <set>
#include <utility>

#include "avatar/common/error.h"

namespace likeness::hmm {

const Hmm& ModelSet::hmm(std::string_view name) const {
  const auto it = hmms.find(name);
  if (it == hmms.end()) throw Error("no HMM named '" + std::string(name) + "' in the model set");
  return it->second;
}

int ModelSet::context_width() const {
  for (const Question& q : questions)
    if (q.context == Context::LeftLeft || q.context == Context::RightRight) return 2;
  return 1;
}

Eigen::MatrixXd left_to_right_transitions(int emitting_states, double self_loop) {
  const int k = emitting_states + 2;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(k, k);
  a(0, 1) = 1.0;
  for (int i = 1; i <= emitting_states; ++i) {
    a(i, i) = self_loop;
    a(i, i + 1) = 1.0 - self_loop;
  }
  return a;
}

int min_frames(const Eigen::MatrixXd& a) {
  const int k = static_cast<int>(a.rows());
  const int exit = k - 1;
  // Breadth-first over emitting states: distance = frames emitted on arrival.
  std::vector<int> frames(k, -1);
  std::deque<int> queue;
  for (int j = 1; j < exit; ++j)
    if (a(0, j) > 0.0) frames[j] = 1, queue.push_back(j);
  int best = -1;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    if (a(i, exit) > 0.0 && (best < 0 || frames[i] < best)) best = frames[i];
    for (int j = 1; j < exit; ++j)
      if (a(i, j) > 0.0 && frames[j] < 0) frames[j] = frames[i] + 1, queue.push_back(j);
  }
  return best;
}

std::string check_transitions(const Eigen::MatrixXd& a) {
  if (a.rows() != a.cols()) return "transition matrix is not square";
  const int k = static_cast<int>(a.rows());
  if (k < 3) return "transition matrix needs at least one emitting state (size >= 3)";
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      if (!std::isfinite(a(i, j)) || a(i, j) < 0.0 || a(i, j) > 1.0)
        return "transition (" + std::to_string(i) + "," + std::to_string(j) + ") is not a probability";
  for (int i = 0; i < k; ++i) {
    if (a(i, 0) != 0.0) return "a transition leads into the entry state";
    if (a(k - 1, i) != 0.0) return "a transition leaves the exit state";
  }
  if (a(0, k - 1) != 0.0) return "entry-to-exit (tee) transitions are not supported";
  for (int i = 0; i < k - 1; ++i)
    if (std::abs(a.row(i).sum() - 1.0) > 1e-6)
      return "transition row " + std::to_string(i) + " sums to " + std::to_string(a.row(i).sum()) + ", not 1";
  if (min_frames(a) < 0) return "the exit cannot be reached from the entry";
  return "";
}

void add_model(ModelSet& set, const std::string& name, const Eigen::MatrixXd& transitions) {
  if (set.hmms.count(name) != 0) throw Error("duplicate HMM name '" + name + "'");
  if (const std::string why = check_transitions(transitions); !why.empty())
    throw Error("HMM '" + name + "': " + why);
  Hmm model;
  model.transition = static_cast<int>(set.transitions.size());
  set.transitions.push_back(transitions);
  const int n = static_cast<int>(transitions.rows()) - 2;
  for (int i = 0; i < n; ++i) {
    model.states.push_back(static_cast<int>(set.states.size()));
    set.states.push_back(State{Eigen::VectorXd::Zero(set.dim), Eigen::VectorXd::Ones(set.dim), 0.0});
  }
  set.hmms.emplace(name, std::move(model));
}

namespace {

void check_tree(const ModelSet& set, const StateTree& tree, const std::string& where) {
  const std::string name = where + ": tree " + tree.centre + "[" + std::to_string(tree.position) + "]";
  if (tree.nodes.empty()) throw Error(name + " has no nodes");
  if (tree.position < 0) throw Error(name + ": negative state position");
  if (tree.transition < 0 || tree.transition >= static_cast<int>(set.transitions.size()))
    throw Error(name + ": transition index out of range");
  const int count = static_cast<int>(tree.nodes.size());
  std::vector<int> parents(count, 0);
  for (int i = 0; i < count; ++i) {
    const TreeNode& node = tree.nodes[i];
    if (node.question < 0) {
      if (node.state < 0 || node.state >= static_cast<int>(set.states.size()))
        throw Error(name + ": node " + std::to_string(i) + " leaf state index out of range");
      continue;
    }
    if (node.question >= static_cast<int>(set.questions.size()))
      throw Error(name + ": node " + std::to_string(i) + " question index out of range");
    // Children after their parent: the tree is acyclic by construction of the check.
    for (const int child : {node.yes, node.no}) {
      if (child <= i || child >= count)
        throw Error(name + ": node " + std::to_string(i) + " child index out of range");
      ++parents[child];
    }
  }
  for (int i = 1; i < count; ++i)
    if (parents[i] != 1) throw Error(name + ": node " + std::to_string(i) + " is not reached exactly once");
}

}  // namespace

namespace {

// Names are single words in the model file.
bool bad_name(const std::string& name) { return name.empty() || name.find_first_of(" \t\r\n#") != std::string::npos; }

}  // namespace

void validate(const ModelSet& set, const std::string& where) {
  if (set.dim <= 0) throw Error(where + ": dimension must be positive");
  const auto bad_vector = [&](const Eigen::VectorXd& v, bool positive) {
    if (v.size() != set.dim) return true;
    for (Eigen::Index d = 0; d < v.size(); ++d)
      if (!std::isfinite(v[d]) || (positive && v[d] <= 0.0)) return true;
    return false;
  };
  if (bad_vector(set.variance_floor, true))
    throw Error(where + ": variance floor must have " + std::to_string(set.dim) + " positive values");
  for (size_t s = 0; s < set.states.size(); ++s) {
    const State& state = set.states[s];
    if (bad_vector(state.mean, false))
      throw Error(where + ": state " + std::to_string(s) + " mean must have " + std::to_string(set.dim) + " finite values");
    if (bad_vector(state.variance, true))
      throw Error(where + ": state " + std::to_string(s) + " variance must have " + std::to_string(set.dim) +
                  " positive finite values");
    if (!std::isfinite(state.occupancy) || state.occupancy < 0.0)
      throw Error(where + ": state " + std::to_string(s) + " occupancy must be >= 0");
  }
  for (size_t t = 0; t < set.transitions.size(); ++t)
    if (const std::string why = check_transitions(set.transitions[t]); !why.empty())
      throw Error(where + ": transition matrix " + std::to_string(t) + ": " + why);
  for (const auto& [name, model] : set.hmms) {
    if (bad_name(name)) throw Error(where + ": HMM name '" + name + "' is empty or has spaces or '#'");
    if (model.states.empty()) throw Error(where + ": HMM '" + name + "' has no states");
    if (model.transition < 0 || model.transition >= static_cast<int>(set.transitions.size()))
      throw Error(where + ": HMM '" + name + "' transition index out of range");
    if (set.transitions[model.transition].rows() != static_cast<Eigen::Index>(model.states.size() + 2))
      throw Error(where + ": HMM '" + name + "' has " + std::to_string(model.states.size()) +
                  " states but its transition matrix is for " +
                  std::to_string(set.transitions[model.transition].rows() - 2));
    for (const int s : model.states)
      if (s < 0 || s >= static_cast<int>(set.states.size()))
        throw Error(where + ": HMM '" + name + "' state index " + std::to_string(s) + " out of range");
  }
  for (const Question& q : set.questions) {
    if (bad_name(q.name) || q.phones.empty()) throw Error(where + ": question '" + q.name + "' is unnamed or empty");
    for (const std::string& p : q.phones)
      if (bad_name(p)) throw Error(where + ": question '" + q.name + "' has a bad phone name '" + p + "'");
  }
  std::set<std::pair<std::string, int>> seen;
  for (const StateTree& tree : set.trees) {
    if (bad_name(tree.centre)) throw Error(where + ": a tree has a bad centre name '" + tree.centre + "'");
    check_tree(set, tree, where);
    if (!seen.insert({tree.centre, tree.position}).second)
      throw Error(where + ": two trees for " + tree.centre + "[" + std::to_string(tree.position) + "]");
  }
  // Positions of a centre are 0..k-1 without gaps, so every state of a triphone has a tree.
  for (const auto& [centre, position] : seen)
    if (position > 0 && seen.count({centre, position - 1}) == 0)
      throw Error(where + ": tree " + centre + "[" + std::to_string(position) + "] has no tree for position " +
                  std::to_string(position - 1));
}

}  // namespace likeness::hmm
