#pragma once
// Sufficient statistics of one Baum-Welch pass: per pool state the soft frame count and the
// first and second moments, per pool transition matrix the expected transition counts. Tied
// states and tied matrices accumulate into one slot, which is what makes tying work in training.
#include <span>
#include <string>
#include <vector>

#include "avatar/hmm/forward_backward.h"

namespace likeness::hmm {

struct Accumulators {
  Eigen::VectorXd occupancy;          // S
  Eigen::MatrixXd sum, sum_squares;   // D x S
  std::vector<Eigen::MatrixXd> transition_counts;
  double log_likelihood = 0.0;        // of the aligned utterances, under the model before update
  long long frames = 0;               // of the aligned utterances
  int utterances = 0;                 // aligned
  std::vector<std::string> skipped;   // ids of utterances too short for their model chain

  explicit Accumulators(const ModelSet& set);
  void add(const Accumulators& other);  // other must be for the same set
};

// Adds one aligned utterance's statistics.
void accumulate(const Network& net, const NodeScores& scores, const ForwardBackward& fb,
                const Eigen::MatrixXd& frames, Accumulators& acc);

struct UpdateOptions {
  // A state (or transition row) with less soft occupancy than this keeps its old parameters: a
  // mean from a fraction of a frame is noise, and a variance from it collapses to the floor.
  double min_occupancy = 1.0;
  bool update_means = true, update_variances = true, update_transitions = true;
};

// Maximum-likelihood update from the statistics; variances floored per dimension. Every state's
// occupancy is set to this pass's value (zero for states no utterance used).
void update_model(ModelSet& set, const Accumulators& acc, const UpdateOptions& options);

}  // namespace likeness::hmm
