#include "avatar/hmm/tree_lookup.h"

#include "avatar/common/error.h"
#include "avatar/hmm/phones.h"
#include "avatar/hmm/triphones.h"

namespace likeness::hmm {
namespace {

// The centre's trees by position, empty when it has none.
std::vector<const StateTree*> trees_of(const ModelSet& set, std::string_view centre) {
  std::vector<const StateTree*> out;
  for (const StateTree& tree : set.trees) {
    if (tree.centre != centre) continue;
    if (out.size() <= static_cast<size_t>(tree.position)) out.resize(tree.position + 1, nullptr);
    out[tree.position] = &tree;
  }
  return out;
}

}  // namespace

int walk_tree(const ModelSet& set, const StateTree& tree, const TriphoneName& name) {
  int node = 0;
  while (tree.nodes[node].question >= 0) {
    const TreeNode& n = tree.nodes[node];
    const Question& q = set.questions[n.question];
    node = answers_yes(q, context_phone(name, q.context)) ? n.yes : n.no;
  }
  return tree.nodes[node].state;
}

ResolvedModel resolve_model(const ModelSet& set, std::string_view name) {
  const TriphoneName parts = parse_triphone(name);
  const bool has_context = !parts.left.empty() || !parts.right.empty() || !parts.left_left.empty() ||
                           !parts.right_right.empty();
  if (const auto exact = set.hmms.find(name); has_context && exact != set.hmms.end())
    return {exact->second.states, exact->second.transition, std::string(name)};
  const std::vector<std::string> chain = backoff_chain(parts.centre);
  for (const std::string& centre : chain) {
    const std::vector<const StateTree*> trees = trees_of(set, centre);
    if (trees.empty()) continue;
    ResolvedModel out;
    out.transition = trees[0]->transition;
    out.source = "tree " + centre;
    for (const StateTree* tree : trees) {
      if (tree == nullptr) throw Error("the trees of '" + centre + "' skip a state position");
      out.states.push_back(walk_tree(set, *tree, parts));
    }
    return out;
  }
  for (const std::string& centre : chain)
    if (const auto model = set.hmms.find(centre); model != set.hmms.end())
      return {model->second.states, model->second.transition, centre};
  throw Error("no model for '" + std::string(name) + "': neither it nor its backoff phones are in the model set");
}

int state_for(const ModelSet& set, std::string_view name, int position) {
  const ResolvedModel model = resolve_model(set, name);
  if (position < 0 || position >= static_cast<int>(model.states.size()))
    throw Error("'" + std::string(name) + "' has " + std::to_string(model.states.size()) + " states, no position " +
                std::to_string(position));
  return model.states[position];
}

}  // namespace likeness::hmm
