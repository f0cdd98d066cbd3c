#include <charconv>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/hmm/model_file.h"

namespace likeness::hmm {
namespace {

// Shortest text that reads back to the same double.
void put(std::ostringstream& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

void put_vector(std::ostringstream& out, const char* key, const Eigen::VectorXd& v) {
  out << key;
  for (Eigen::Index d = 0; d < v.size(); ++d) out << ' ', put(out, v[d]);
  out << '\n';
}

const char* context_letters(Context c) {
  switch (c) {
    case Context::Left: return "L";
    case Context::Right: return "R";
    case Context::LeftLeft: return "LL";
    case Context::RightRight: return "RR";
  }
  return "?";
}

}  // namespace

std::string format_model_set(const ModelSet& set) {
  std::ostringstream out;
  out << "likeness-hmm " << kModelFileVersion << "\ndim " << set.dim << "\nfps ";
  put(out, set.feature_fps);
  out << '\n';
  put_vector(out, "floor", set.variance_floor);
  out << "states " << set.states.size() << '\n';
  for (size_t s = 0; s < set.states.size(); ++s) {
    out << "state " << s << ' ';
    put(out, set.states[s].occupancy);
    out << '\n';
    put_vector(out, "mean", set.states[s].mean);
    put_vector(out, "var", set.states[s].variance);
  }
  out << "transitions " << set.transitions.size() << '\n';
  for (size_t t = 0; t < set.transitions.size(); ++t) {
    const Eigen::MatrixXd& a = set.transitions[t];
    out << "transition " << t << ' ' << a.rows() << '\n';
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      for (Eigen::Index j = 0; j < a.cols(); ++j) {
        if (j > 0) out << ' ';
        put(out, a(i, j));
      }
      out << '\n';
    }
  }
  out << "hmms " << set.hmms.size() << '\n';
  for (const auto& [name, model] : set.hmms) {
    out << "hmm " << name << ' ' << model.transition << ' ' << model.states.size();
    for (const int s : model.states) out << ' ' << s;
    out << '\n';
  }
  out << "questions " << set.questions.size() << '\n';
  for (const Question& q : set.questions) {
    out << "question " << q.name << ' ' << context_letters(q.context) << ' ' << q.phones.size();
    for (const std::string& p : q.phones) out << ' ' << p;
    out << '\n';
  }
  out << "trees " << set.trees.size() << '\n';
  for (const StateTree& tree : set.trees) {
    out << "tree " << tree.centre << ' ' << tree.position << ' ' << tree.transition << ' ' << tree.nodes.size() << '\n';
    for (const TreeNode& node : tree.nodes) {
      if (node.question < 0)
        out << "leaf " << node.state << '\n';
      else
        out << "node " << node.question << ' ' << node.yes << ' ' << node.no << '\n';
    }
  }
  out << "end\n";
  return out.str();
}

void save_model_set(const ModelSet& set, const std::filesystem::path& path) {
  validate(set, "saving " + path.string());
  const std::string text = format_model_set(set);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace likeness::hmm
