#pragma once
// Tied states for any model name at synthesis time (paper, section 4), including triphones that
// training never saw and centre phones it never saw.
//
// Resolution of a name, first match wins:
//   1. a triphone (a name with a context) that has an HMM of its own: a trained triphone;
//   2. the first phone on the backoff chain of the centre (the centre itself, then
//      backoff_centre() of it, ... to SIL; phones.h) that has trees: its trees walked with the
//      name's contexts (a missing context reads as SIL). So "L-SH+R" in a GRID model is answered
//      by CH's trees asked about L and R, and a bare "CH" by CH's trees with SIL contexts;
//   3. the first phone on the same chain that has an HMM: SIL, or a monophone-only set. A
//      monophone set should therefore hold only trained models: an untrained one would answer.
#include <string_view>
#include <vector>

#include "avatar/hmm/model_set.h"
#include "avatar/hmm/triphones.h"

namespace likeness::hmm {

struct ResolvedModel {
  std::vector<int> states;  // pool indices, one per emitting position
  int transition = -1;      // pool index of the transition matrix (durations, eq. 2)
  std::string source;       // what answered: the HMM's name or "tree <centre>"
};

// Throws likeness::Error when the name is not a CMU phone (or triphone of them) the set can
// answer for, e.g. an empty set.
ResolvedModel resolve_model(const ModelSet& set, std::string_view name);

// resolve_model(set, name).states[position]; throws likeness::Error when position is out of range.
int state_for(const ModelSet& set, std::string_view name, int position);

// Walks one tree with the contexts of `name` (a missing one reads as SIL); returns the leaf's
// pool state.
int walk_tree(const ModelSet& set, const StateTree& tree, const TriphoneName& name);

}  // namespace likeness::hmm
