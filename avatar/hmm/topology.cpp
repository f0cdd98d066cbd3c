#include "avatar/hmm/topology.h"

#include "avatar/hmm/phones.h"

namespace likeness::hmm {

Eigen::MatrixXd paper_topology(std::string_view name, double self_loop) {
  return left_to_right_transitions(name == kSilence ? kSilenceStates : kPhoneStates, self_loop);
}

ModelSet make_monophone_set(int dim, std::span<const std::string> names, double self_loop) {
  ModelSet set;
  set.dim = dim;
  set.variance_floor = Eigen::VectorXd::Ones(dim);  // replaced by flat_start
  for (const std::string& name : names) add_model(set, name, paper_topology(name, self_loop));
  return set;
}

}  // namespace likeness::hmm
