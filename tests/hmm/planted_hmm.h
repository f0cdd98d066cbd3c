#pragma once
// Planted truth for the HMM tests: a small HMM set with known Gaussians and transitions, and
// utterances sampled from it with their true state paths, so training and alignment can be
// checked against the answer.
#include <random>
#include <string>
#include <vector>

#include "avatar/hmm/model_set.h"

namespace likeness::hmm::testing {

struct SampledUtterance {
  Utterance utterance;
  std::vector<int> true_states;  // pool state per frame
  std::vector<int> model_starts;  // first frame of each model of the transcription
};

// Draws one utterance of the concatenated models: each model starts in state 1, self-loops or
// moves on by its transition matrix, and each frame is a sample of the current state's Gaussian.
inline SampledUtterance sample_utterance(const ModelSet& set, const std::vector<std::string>& models,
                                         std::mt19937& rng, const std::string& id) {
  SampledUtterance out;
  out.utterance.id = id;
  out.utterance.models = models;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::VectorXd> frames;
  for (const std::string& name : models) {
    const Hmm& model = set.hmm(name);
    const Eigen::MatrixXd& a = set.transitions[model.transition];
    const int n = static_cast<int>(model.states.size());
    out.model_starts.push_back(static_cast<int>(frames.size()));
    int i = 1;  // left-to-right from the first emitting state
    while (i <= n) {
      const State& state = set.states[model.states[i - 1]];
      Eigen::VectorXd x(set.dim);
      for (int d = 0; d < set.dim; ++d) x[d] = state.mean[d] + std::sqrt(state.variance[d]) * normal(rng);
      frames.push_back(x);
      out.true_states.push_back(model.states[i - 1]);
      // Next state by the row's probabilities (self, next, or exit when i == n).
      const double u = uniform(rng);
      double cumulative = 0.0;
      int next = n + 1;
      for (int j = 1; j <= n + 1; ++j) {
        cumulative += a(i, j);
        if (u < cumulative) {
          next = j;
          break;
        }
      }
      i = next;
    }
  }
  out.utterance.observations.resize(static_cast<Eigen::Index>(frames.size()), set.dim);
  for (size_t t = 0; t < frames.size(); ++t) out.utterance.observations.row(static_cast<Eigen::Index>(t)) = frames[t];
  return out;
}

inline void set_state(ModelSet& set, const std::string& model, int position, const Eigen::VectorXd& mean,
                      const Eigen::VectorXd& variance) {
  State& s = set.states[set.hmm(model).states[position]];
  s.mean = mean;
  s.variance = variance;
}

// The truth of the training tests: D = 3, models A and B (2 states) and SIL (3 states), means
// apart by a few standard deviations, self-loops 0.55 .. 0.8.
inline ModelSet planted_three_models() {
  ModelSet set;
  set.dim = 3;
  set.variance_floor = Eigen::VectorXd::Constant(3, 1e-3);
  Eigen::MatrixXd a = left_to_right_transitions(2, 0.6);
  a(2, 2) = 0.75, a(2, 3) = 0.25;
  add_model(set, "A", a);
  Eigen::MatrixXd b = left_to_right_transitions(2, 0.7);
  b(1, 1) = 0.55, b(1, 2) = 0.45;
  add_model(set, "B", b);
  add_model(set, "SIL", left_to_right_transitions(3, 0.8));
  const auto v = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z).eval(); };
  set_state(set, "A", 0, v(2.0, 0.0, 0.0), v(0.25, 0.3, 0.2));
  set_state(set, "A", 1, v(2.0, 2.0, 0.5), v(0.2, 0.25, 0.3));
  set_state(set, "B", 0, v(-2.0, 0.0, 1.0), v(0.3, 0.2, 0.25));
  set_state(set, "B", 1, v(-1.5, -2.0, 1.0), v(0.25, 0.25, 0.25));
  set_state(set, "SIL", 0, v(0.0, 0.5, -2.0), v(0.2, 0.2, 0.2));
  set_state(set, "SIL", 1, v(0.0, -0.5, -3.0), v(0.3, 0.3, 0.2));
  set_state(set, "SIL", 2, v(0.5, 0.0, -2.0), v(0.2, 0.3, 0.3));
  return set;
}

// SIL, 3 to 6 random A/B, SIL: the shape of a GRID transcription.
inline std::vector<std::string> random_transcription(std::mt19937& rng) {
  std::uniform_int_distribution<int> length(3, 6), coin(0, 1);
  std::vector<std::string> models = {"SIL"};
  for (int k = length(rng); k > 0; --k) models.push_back(coin(rng) ? "A" : "B");
  models.push_back("SIL");
  return models;
}

inline std::vector<SampledUtterance> sample_corpus(const ModelSet& truth, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<SampledUtterance> out;
  for (int k = 0; k < count; ++k)
    out.push_back(sample_utterance(truth, random_transcription(rng), rng, "utt" + std::to_string(k)));
  return out;
}

inline std::vector<Utterance> utterances_of(const std::vector<SampledUtterance>& sampled) {
  std::vector<Utterance> out;
  for (const SampledUtterance& s : sampled) out.push_back(s.utterance);
  return out;
}

// The same topology as `truth` with every state and transition still to be learned.
inline ModelSet untrained_copy(const ModelSet& truth) {
  ModelSet set;
  set.dim = truth.dim;
  for (const auto& [name, model] : truth.hmms)
    add_model(set, name, left_to_right_transitions(static_cast<int>(model.states.size()), 0.6));
  return set;
}

}  // namespace likeness::hmm::testing
