#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/word_line_reader.h"
#include "avatar/hmm/model_file.h"

namespace likeness::hmm {
namespace {

// Bounds that no real model reaches but that stop a corrupt count from allocating gigabytes.
constexpr long long kMaxDim = 4096, kMaxCount = 10'000'000, kMaxMatrix = 66, kMaxPhones = 1000;

// The shared line reader plus this format's two record shapes.
class Reader : public WordLineReader {
 public:
  using WordLineReader::WordLineReader;

  // "key v_1 .. v_dim" as a vector; positive values only when asked.
  Eigen::VectorXd vector(const std::string& key, int dim, bool positive, const std::string& what) {
    line(key);
    expect_words(static_cast<size_t>(dim) + 1, what);
    Eigen::VectorXd v(dim);
    for (int d = 0; d < dim; ++d) {
      v[d] = real(d + 1, what);
      if (positive && v[d] <= 0.0) fail(what + " value " + std::to_string(d) + " is " + words()[d + 1] + ", not positive");
    }
    return v;
  }

  long long count(const std::string& key, long long high) {
    line(key);
    expect_words(2, "'" + key + " <count>'");
    return integer(1, 0, high, key);
  }
};

void read_states(Reader& r, ModelSet& set) {
  const long long states = r.count("states", kMaxCount);
  set.states.resize(static_cast<size_t>(states));
  for (long long s = 0; s < states; ++s) {
    r.line("state");
    r.expect_words(3, "'state <index> <occupancy>'");
    r.sequence_number(1, s, "state index");
    State& state = set.states[s];
    state.occupancy = r.real(2, "occupancy");
    if (state.occupancy < 0.0) r.fail("occupancy is negative");
    state.mean = r.vector("mean", set.dim, false, "state " + std::to_string(s) + " mean");
    state.variance = r.vector("var", set.dim, true, "state " + std::to_string(s) + " variance");
  }
}

void read_transitions(Reader& r, ModelSet& set) {
  const long long count = r.count("transitions", kMaxCount);
  for (long long t = 0; t < count; ++t) {
    r.line("transition");
    r.expect_words(3, "'transition <index> <size>'");
    r.sequence_number(1, t, "transition index");
    const int k = static_cast<int>(r.integer(2, 3, kMaxMatrix, "transition matrix size"));
    Eigen::MatrixXd a(k, k);
    for (int i = 0; i < k; ++i) {
      r.line("");
      r.expect_words(static_cast<size_t>(k), "transition " + std::to_string(t) + " row " + std::to_string(i));
      for (int j = 0; j < k; ++j) a(i, j) = r.real(j, "transition " + std::to_string(t));
      // Row sums here, so the error names the row's line; the rest of the structure below.
      if (i + 1 < k && std::abs(a.row(i).sum() - 1.0) > 1e-6)
        r.fail("transition " + std::to_string(t) + " row " + std::to_string(i) + " sums to " +
               std::to_string(a.row(i).sum()) + ", not 1");
    }
    if (const std::string why = check_transitions(a); !why.empty()) r.fail("transition " + std::to_string(t) + ": " + why);
    set.transitions.push_back(std::move(a));
  }
}

void read_hmms(Reader& r, ModelSet& set) {
  const long long count = r.count("hmms", kMaxCount);
  for (long long h = 0; h < count; ++h) {
    const std::vector<std::string>& w = r.line("hmm");
    if (w.size() < 4) r.fail("expected 'hmm <name> <transition> <n> <states...>'");
    const std::string name = w[1];
    Hmm model;
    model.transition = static_cast<int>(
        r.integer(2, 0, static_cast<long long>(set.transitions.size()) - 1, "HMM '" + name + "' transition index"));
    const long long n = r.integer(3, 1, kMaxMatrix - 2, "HMM '" + name + "' state count");
    r.expect_words(static_cast<size_t>(n) + 4, "HMM '" + name + "'");
    if (set.transitions[model.transition].rows() != n + 2)
      r.fail("HMM '" + name + "' has " + std::to_string(n) + " states but transition " +
             std::to_string(model.transition) + " is for " + std::to_string(set.transitions[model.transition].rows() - 2));
    for (long long k = 0; k < n; ++k)
      model.states.push_back(static_cast<int>(r.integer(static_cast<size_t>(k) + 4, 0,
                                                        static_cast<long long>(set.states.size()) - 1,
                                                        "HMM '" + name + "' state index")));
    if (!set.hmms.emplace(name, std::move(model)).second) r.fail("duplicate HMM '" + name + "'");
  }
}

void read_questions(Reader& r, ModelSet& set) {
  const long long count = r.count("questions", kMaxCount);
  for (long long q = 0; q < count; ++q) {
    const std::vector<std::string>& w = r.line("question");
    if (w.size() < 4) r.fail("expected 'question <name> <L|R|LL|RR> <k> <phones...>'");
    Question question;
    question.name = w[1];
    if (w[2] == "L") question.context = Context::Left;
    else if (w[2] == "R") question.context = Context::Right;
    else if (w[2] == "LL") question.context = Context::LeftLeft;
    else if (w[2] == "RR") question.context = Context::RightRight;
    else r.fail("question '" + question.name + "': context must be L, R, LL or RR");
    const long long k = r.integer(3, 1, kMaxPhones, "question '" + question.name + "' phone count");
    r.expect_words(static_cast<size_t>(k) + 4, "question '" + question.name + "'");
    question.phones.assign(w.begin() + 4, w.end());
    set.questions.push_back(std::move(question));
  }
}

void read_trees(Reader& r, ModelSet& set) {
  const long long count = r.count("trees", kMaxCount);
  for (long long t = 0; t < count; ++t) {
    r.line("tree");
    r.expect_words(5, "'tree <centre> <position> <transition> <nodes>'");
    StateTree tree;
    tree.centre = r.words()[1];
    tree.position = static_cast<int>(r.integer(2, 0, kMaxMatrix, "tree position"));
    tree.transition = static_cast<int>(
        r.integer(3, 0, static_cast<long long>(set.transitions.size()) - 1, "tree transition index"));
    const long long nodes = r.integer(4, 1, kMaxCount, "tree node count");
    for (long long n = 0; n < nodes; ++n) {
      const std::vector<std::string>& w = r.line("");
      TreeNode node;
      if (w[0] == "leaf") {
        r.expect_words(2, "'leaf <state>'");
        node.state = static_cast<int>(r.integer(1, 0, static_cast<long long>(set.states.size()) - 1, "leaf state index"));
      } else if (w[0] == "node") {
        r.expect_words(4, "'node <question> <yes> <no>'");
        node.question = static_cast<int>(
            r.integer(1, 0, static_cast<long long>(set.questions.size()) - 1, "node question index"));
        // Children come after their parent, which rules out cycles.
        node.yes = static_cast<int>(r.integer(2, n + 1, nodes - 1, "node 'yes' child"));
        node.no = static_cast<int>(r.integer(3, n + 1, nodes - 1, "node 'no' child"));
      } else {
        r.fail("expected 'node' or 'leaf', found '" + w[0] + "'");
      }
      tree.nodes.push_back(node);
    }
    set.trees.push_back(std::move(tree));
  }
}

}  // namespace

ModelSet parse_model_set(const std::string& text, const std::string& source, std::optional<int> expected_dim) {
  Reader r(text, source);
  int version = 0;
  {
    const std::vector<std::string>& w = r.line("");
    if (w[0] != "likeness-hmm") r.fail("not a likeness HMM file (bad magic '" + w[0] + "')");
    // Version 1 (no frame rate, 25 fps implied) is still read: models trained before the rate
    // was recorded keep working.
    if (w.size() == 2 && w[1] == "1") version = 1;
    else if (w.size() == 2 && w[1] == std::to_string(kModelFileVersion)) version = kModelFileVersion;
    else
      r.fail("unsupported HMM file version '" + (w.size() > 1 ? w[1] : std::string()) + "' (this build reads versions 1 to " +
             std::to_string(kModelFileVersion) + ")");
  }
  ModelSet set;
  set.dim = static_cast<int>(r.count("dim", kMaxDim));
  if (set.dim == 0) r.fail("dimension must be positive");
  if (expected_dim && *expected_dim != set.dim)
    r.fail("model dimension " + std::to_string(set.dim) + " does not match the expected " + std::to_string(*expected_dim));
  if (version >= 2) {
    r.line("fps");
    r.expect_words(2, "'fps <frames per second>'");
    set.feature_fps = r.real(1, "frame rate");
    if (!(set.feature_fps > 0.0) || set.feature_fps > 1000.0) r.fail("frame rate must be in (0, 1000] frames per second");
  }
  set.variance_floor = r.vector("floor", set.dim, true, "variance floor");
  read_states(r, set);
  read_transitions(r, set);
  read_hmms(r, set);
  read_questions(r, set);
  read_trees(r, set);
  r.line("end");
  if (!r.at_end()) r.fail("unexpected content after 'end'");
  // What a line-by-line reader cannot see: tree shapes, gaps in tree positions.
  validate(set, source);
  return set;
}

ModelSet load_model_set(const std::filesystem::path& path, std::optional<int> expected_dim) {
  return parse_model_set(read_file(path), path.string(), expected_dim);
}

}  // namespace likeness::hmm
