#pragma once
// The graph that forward-backward and Viterbi run on: the emitting states of a sequence (or a
// lattice) of model instances, with the HTK exit-to-entry joins folded into direct arcs between
// emitting states of consecutive models. Tee models do not exist (check_transitions), so every
// arc consumes exactly one frame and the recursions need no non-emitting pass.
//
// A chain is one model after another (a training transcription). A word network allows several
// pronunciations per word: every last model of word w's alternatives joins every first model of
// word w+1's, so Viterbi picks one alternative per word without enumerating the combinations.
#include <span>
#include <string>
#include <vector>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

// Alternative phone-level (model-level) pronunciations of one word, e.g. {{B IH1 N},
// {B IH1 N SIL}} as the paper's dictionary gives.
struct WordAlternatives {
  std::string word;
  std::vector<std::vector<std::string>> pronunciations;
};

// A transition-matrix entry that an arc's traversal counts towards.
struct TransitionCell {
  int transition = -1, row = 0, col = 0;
};

struct ModelInstance {
  std::string name;
  int transition = -1;
  int first_node = 0, node_count = 0;
  int word = -1, alternative = -1;  // its place in a word network (0, 0 for a chain)
};

struct NetworkArc {
  int from = 0, to = 0;
  double log_prob = 0.0;
  TransitionCell cell, entry_cell;  // entry_cell.transition < 0 for arcs inside one model
};

struct Network {
  std::vector<ModelInstance> instances;
  std::vector<int> node_state, node_instance, node_position;  // per emitting node
  std::vector<double> log_entry, log_exit;                      // per node; kLogZero if none
  std::vector<TransitionCell> entry_cell, exit_cell;            // per node
  std::vector<NetworkArc> arcs;          // sorted by destination
  std::vector<int> in_begin;             // arcs[in_begin[j] .. in_begin[j+1]) end at node j
  std::vector<int> out_arcs, out_begin;  // arc indices grouped by source node, same layout
  int min_frames = 0;                    // shortest utterance the network can emit

  int node_count() const { return static_cast<int>(node_state.size()); }
};

// Throws likeness::Error naming the model when a name is unknown, or when `models` is empty.
Network chain_network(const ModelSet& set, std::span<const std::string> models);

// Throws likeness::Error when there are no words, a word has no pronunciation, a pronunciation
// is empty (an optional word needs a non-empty alternative such as SIL) or a name is unknown.
Network word_network(const ModelSet& set, std::span<const WordAlternatives> words);

}  // namespace likeness::hmm
