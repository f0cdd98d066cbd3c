#pragma once
// The paper's topologies (section 3.1, figure 1): every phone, stressed and unstressed vowel
// variants included, is a 2-state left-to-right HMM (onset and end of the phone), SIL a 3-state
// one; self-loop and next, no skips (so a phone lasts at least 2 frames and SIL 3).
#include <span>
#include <string>
#include <string_view>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm {

inline constexpr int kPhoneStates = 2, kSilenceStates = 3;

// left_to_right_transitions() with the paper's state count for `name`.
Eigen::MatrixXd paper_topology(std::string_view name, double self_loop = 0.6);

// A set of `names` with the paper's topologies, states still to be flat-started.
ModelSet make_monophone_set(int dim, std::span<const std::string> names, double self_loop = 0.6);

}  // namespace likeness::hmm
