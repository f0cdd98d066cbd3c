#pragma once
// The HMM set of the paper's section 3.2: one diagonal Gaussian per emitting state, states kept in
// a shared pool so that tying (triphones after clustering) is just two HMMs naming the same
// index; transition matrices likewise pooled, so a triphone can share its monophone's matrix.
//
// Transition matrices follow HTK: (n+2) x (n+2) for n emitting states, row/column 0 the
// non-emitting entry and n+1 the non-emitting exit; a(0, j) is the probability of starting in
// emitting state j and a(i, n+1) of leaving the model from i. A direct entry-to-exit ("tee")
// transition is not supported: every model consumes at least one frame. With the left-to-right
// topology (self-loop + next, no skips) a model of n states takes at least n frames, so a phone
// lasts >= 2 frames (80 ms at 25 fps) and SIL >= 3.
#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace likeness::hmm {

// One utterance: frames as rows (T x D) and the transcription as a sequence of HMM names; the
// utterance HMM is their concatenation.
struct Utterance {
  std::string id;
  Eigen::MatrixXd observations;
  std::vector<std::string> models;
};

struct State {
  Eigen::VectorXd mean;      // D
  Eigen::VectorXd variance;  // D, diagonal covariance, never below ModelSet::variance_floor
  double occupancy = 0.0;    // soft frame count of the last re-estimation pass (tree clustering)
};

struct Hmm {
  std::vector<int> states;  // pool indices of the emitting states, in order
  int transition = -1;      // index into ModelSet::transitions
};

// A decision-tree question: "is the left (right) neighbour one of `phones`?" LeftLeft and
// RightRight ask about the phone two away (quinphone names, triphones.h).
enum class Context { Left, Right, LeftLeft, RightRight };
struct Question {
  std::string name;  // e.g. L_Bilabial
  Context context = Context::Left;
  std::vector<std::string> phones;  // exact names as they appear in triphone names (AA1, B, SIL)
};

// A node is a leaf when question < 0; then `state` is its tied pool state.
struct TreeNode {
  int question = -1;
  int yes = -1, no = -1;
  int state = -1;
};

// One tree per centre phone and emitting-state position; node 0 is the root.
struct StateTree {
  std::string centre;
  int position = 0;
  int transition = -1;  // the transition matrix the centre's triphones share
  std::vector<TreeNode> nodes;
};

struct ModelSet {
  int dim = 0;
  // Variances never go below this (set by flat_start as a fraction of the global variance):
  // a state that sees few, nearly equal frames would otherwise get a variance near zero and a
  // likelihood spike that captures the alignment.
  Eigen::VectorXd variance_floor;
  // Frames per second of the observations the set was trained on: the delta features are per
  // frame at this rate, so synthesis needs it to generate trajectories in the model's time base.
  double feature_fps = 25.0;
  std::vector<State> states;
  std::vector<Eigen::MatrixXd> transitions;
  std::map<std::string, Hmm, std::less<>> hmms;
  std::vector<Question> questions;  // referenced by trees
  std::vector<StateTree> trees;

  // Throws likeness::Error naming the model when it is absent.
  const Hmm& hmm(std::string_view name) const;
  // Neighbours per side its context-dependent names carry: 2 when a question asks about a phone
  // two away (quinphones), else 1 (triphones). Synthesis names its models the same way.
  int context_width() const;
  int emitting_count(const Hmm& model) const { return static_cast<int>(model.states.size()); }
};

// HTK-style matrix for n emitting states, left to right: self-loop p, next 1 - p, no skips.
// 0.6 is the flat-start choice (mean stay of 1/(1-0.6) = 2.5 frames per state, 5 for a phone:
// 200 ms, about a syllable's length at 25 fps); Baum-Welch re-estimates it.
Eigen::MatrixXd left_to_right_transitions(int emitting_states, double self_loop = 0.6);

// Adds a model with fresh states (zero mean, unit variance until flat_start) and its own copy of
// `transitions`. Throws likeness::Error on a duplicate name or an invalid matrix.
void add_model(ModelSet& set, const std::string& name, const Eigen::MatrixXd& transitions);

// Shortest number of frames a model can emit (entry to exit); -1 when the exit is unreachable.
int min_frames(const Eigen::MatrixXd& transitions);

// Checks an HTK-style matrix: square, >= 3, probabilities in [0, 1], rows 0..n sum to 1,
// nothing into the entry or out of the exit, no tee, exit reachable. Returns "" or the cause.
std::string check_transitions(const Eigen::MatrixXd& transitions);

// Every invariant of the set (dims, positive finite variances, indices in range, trees
// well formed); throws likeness::Error("<where>: <cause>").
void validate(const ModelSet& set, const std::string& where);

}  // namespace likeness::hmm
