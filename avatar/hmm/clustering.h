#pragma once
// Decision-tree state clustering (paper, section 3.2; HTK's TB command): for each centre phone
// and each emitting-state position, one binary tree whose questions ask about the left or right
// neighbour. A node's states are pooled into one Gaussian; a split is chosen to maximise the
// log-likelihood gain of the training frames under the pooled Gaussians, computed from each
// state's occupancy, mean and variance alone (no data re-read):
//
//   L(S) = -1/2 occ(S) (D (1 + log 2 pi) + sum_d log var_d(S)),   gain = L(yes) + L(no) - L(S)
//
// with var(S) the occupancy-weighted pooled variance about the pooled mean (floored as in
// training). Each state's second moment is rebuilt as occ (var + mean^2) from its stored, floored
// variance: exact unless the floor was binding, and then conservative. Growth stops at a node when the best gain is below `min_gain`, or when every split
// would leave a child below `min_occupancy` frames. Each leaf becomes one tied state.
//
// Unlike HTK there is no final merge of leaves across different parents: a tree's leaves are
// exactly its partition. Leaves of different centres are never merged.
#include <span>
#include <string>
#include <vector>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

struct ClusterOptions {
  double min_gain = 0.0;       // log-likelihood units (HTK's TB threshold)
  double min_occupancy = 0.0;  // soft frames per child (HTK's RO)
};

struct TreeSummary {
  std::string centre;
  int position = 0;
  int triphones = 0;
  int leaves = 0;
  double gain = 0.0;           // total over the tree's splits
  std::string root_question;   // "" when the root is a leaf
};

struct ClusterReport {
  std::vector<TreeSummary> trees;
  int states_before = 0, states_after = 0;
};

// Clusters the states of every triphone HMM (a name with '-' or '+') in place: the triphones'
// states become the leaves' tied states, states nothing uses any more are dropped from the pool,
// and set.questions / set.trees are replaced by `questions` and the new trees. Monophones (and
// SIL) keep their states. Uses each state's occupancy of the last Baum-Welch pass; a state shared
// by several triphones before clustering counts once, split evenly between them.
ClusterReport cluster_states(ModelSet& set, std::span<const Question> questions, const ClusterOptions& options);

// One line per tree, for the training log.
std::string describe(const TreeSummary& tree);

}  // namespace likeness::hmm
