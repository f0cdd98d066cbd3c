#pragma once
// The HMM set on disk, a versioned text format (numbers in shortest round-trip form, so a
// save-load cycle is exact):
//
//   likeness-hmm 2
//   dim D
//   fps F                                 frame rate of the training features (version 2; a
//                                         version 1 file has none and means 25, GRID's video)
//   floor f_1 .. f_D                      variance floor
//   states N
//   state i OCC                            N times, i = 0..N-1, OCC the last pass's occupancy
//   mean m_1 .. m_D
//   var v_1 .. v_D                          all > 0
//   transitions M
//   transition i K                          M times; K = emitting states + 2
//   a_00 .. a_0(K-1)                        K rows, HTK layout (model_set.h)
//   hmms H
//   hmm NAME T n s_1 .. s_n                 H times: transition index, emitting state indices
//   questions Q
//   question NAME L|R k p_1 .. p_k          Q times
//   trees R
//   tree CENTRE POSITION T NODES            R times, then NODES lines, node 0 the root:
//   node Q YES NO                            an internal node: question, children (after it)
//   leaf S                                   a leaf: its tied state
//   end
//
// Blank lines and lines starting with '#' are ignored. Loading checks everything (magic,
// version, counts, number of values per line, finite numbers, positive variances, indices in
// range, transition rows summing to 1, tree structure, the closing "end" so a truncated file
// is caught) and throws likeness::Error "<file>:<line>: <cause>".
#include <filesystem>
#include <optional>
#include <string>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

inline constexpr int kModelFileVersion = 2;

std::string format_model_set(const ModelSet& set);

// `expected_dim`, when given, must match the file's dimension (e.g. 27 for the paper's features).
ModelSet parse_model_set(const std::string& text, const std::string& source_name,
                         std::optional<int> expected_dim = std::nullopt);

ModelSet load_model_set(const std::filesystem::path& path, std::optional<int> expected_dim = std::nullopt);

// Validates first, then writes atomically (a temporary beside the file, renamed into place).
void save_model_set(const ModelSet& set, const std::filesystem::path& path);

}  // namespace likeness::hmm
