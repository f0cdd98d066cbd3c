#include "avatar/train/model_files.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/text_line_reader.h"

namespace likeness::train {
namespace {

// The project's numeric line reader plus this file's record shapes.
class Reader : public TextLineReader {
 public:
  using TextLineReader::TextLineReader;
  long keyed(const char* key, long lo, long hi) {
    auto l = line(key);
    std::string word;
    long v = 0;
    if (!(l >> word >> v) || word != key) fail(std::string("expected '") + key + " <number>'");
    if (v < lo || v > hi) fail(std::string(key) + " " + std::to_string(v) + " is out of range");
    line_ends(l, std::string("'") + key + " " + std::to_string(v) + "'");
    return v;
  }
  // Returns the file's version, 1 to `newest`.
  int magic(const char* expected, int newest = 1) {
    auto l = line("the header");
    std::string m;
    int version = 0;
    if (!(l >> m) || m != expected) fail(std::string("not a ") + expected + " file (bad magic)");
    if (!(l >> version) || version < 1 || version > newest)
      fail(newest == 1 ? std::string("unsupported version (this build reads version 1)")
                       : "unsupported version (this build reads versions 1 to " + std::to_string(newest) + ")");
    line_ends(l, "the header");
    return version;
  }
  void numbers(Eigen::Ref<Eigen::VectorXd> out, const char* what) {
    auto l = line(what);
    for (Eigen::Index i = 0; i < out.size(); ++i)
      if (!(l >> out[i]) || !std::isfinite(out[i])) fail(std::string("expected ") + std::to_string(out.size()) +
                                                          " finite numbers for " + what);
    line_ends(l, std::to_string(out.size()) + " numbers for " + what);
  }
};

void save_text(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace

void save_landmark_model(const LandmarkModel& m, const std::filesystem::path& path) {
  std::ostringstream out;
  out.precision(10);
  out << "likeness-landmarks 1\npoints 68\nmodes " << m.modes.cols() << "\ntotal_variance " << m.total_variance
      << "\nvariances";
  for (Eigen::Index k = 0; k < m.variances.size(); ++k) out << ' ' << m.variances[k];
  out << "\nreference\n";
  for (int i = 0; i < 68; ++i) out << m.reference(0, i) << ' ' << m.reference(1, i) << '\n';
  for (Eigen::Index k = 0; k < m.modes.cols(); ++k) {
    out << "mode " << k + 1 << '\n';
    for (int i = 0; i < 68; ++i) out << m.modes(2 * i, k) << ' ' << m.modes(2 * i + 1, k) << '\n';
  }
  save_text(path, out.str());
}

LandmarkModel load_landmark_model(const std::filesystem::path& path) {
  Reader r(read_file(path), path.string());
  r.magic("likeness-landmarks");
  if (r.keyed("points", 68, 68) != 68) r.fail("expected 68 points");
  const long n = r.keyed("modes", 1, 136);
  LandmarkModel m;
  {
    auto l = r.line("total_variance");
    std::string word;
    if (!(l >> word >> m.total_variance) || word != "total_variance" || !(m.total_variance >= 0))
      r.fail("expected 'total_variance <non-negative number>'");
    r.line_ends(l, "total_variance");
  }
  {
    auto l = r.line("variances");
    std::string word;
    l >> word;
    if (word != "variances") r.fail("expected 'variances ...'");
    m.variances.resize(n);
    for (long k = 0; k < n; ++k)
      if (!(l >> m.variances[k]) || !(m.variances[k] >= 0)) r.fail("expected " + std::to_string(n) + " variances");
    r.line_ends(l, std::to_string(n) + " variances");
  }
  if (r.line("reference").str() != "reference") r.fail("expected 'reference'");
  m.reference.resize(2, 68);
  for (int i = 0; i < 68; ++i) r.numbers(m.reference.col(i), "a reference point");
  m.modes.resize(136, n);
  for (long k = 0; k < n; ++k) {
    if (r.line("a mode header").str() != "mode " + std::to_string(k + 1)) r.fail("expected 'mode " + std::to_string(k + 1) + "'");
    for (int i = 0; i < 68; ++i) {
      Eigen::Vector2d d;
      r.numbers(d, "a mode point");
      m.modes(2 * i, k) = d.x();
      m.modes(2 * i + 1, k) = d.y();
    }
  }
  r.expect_end("mode " + std::to_string(n));
  return m;
}

void save_alphas(const std::vector<ClipAlphas>& clips, int modes, const std::filesystem::path& path) {
  std::ostringstream out;
  out.precision(7);
  out << "likeness-alphas 1\nmodes " << modes << "\nclips " << clips.size() << '\n';
  for (const auto& c : clips) {
    out << "clip " << c.id << ' ' << c.alphas.rows() << '\n';
    for (Eigen::Index f = 0; f < c.alphas.rows(); ++f) {
      for (Eigen::Index k = 0; k < c.alphas.cols(); ++k) out << (k ? " " : "") << c.alphas(f, k);
      out << '\n';
    }
  }
  save_text(path, out.str());
}

std::vector<ClipAlphas> load_alphas(const std::filesystem::path& path) {
  Reader r(read_file(path), path.string());
  r.magic("likeness-alphas");
  const long n = r.keyed("modes", 1, 64);
  const long count = r.keyed("clips", 0, 1'000'000);
  std::vector<ClipAlphas> clips(static_cast<size_t>(count));
  for (auto& c : clips) {
    auto l = r.line("a clip header");
    std::string word;
    long frames = 0;
    if (!(l >> word >> c.id >> frames) || word != "clip" || frames < 1 || frames > 100000)
      r.fail("expected 'clip ID FRAMES'");
    r.line_ends(l, "'clip ID FRAMES'");
    c.alphas.resize(frames, n);
    for (long f = 0; f < frames; ++f) {
      Eigen::VectorXd row(n);
      r.numbers(row, "a frame's alphas");
      c.alphas.row(f) = row.transpose();
    }
  }
  r.expect_end("the last clip (" + std::to_string(count) + " counted)");
  return clips;
}

std::string files_fingerprint(const std::vector<std::filesystem::path>& files) {
  uint64_t hash = 14695981039346656037ull;
  const auto mix = [&](std::string_view bytes) {
    for (const char c : bytes) hash = (hash ^ uint8_t(c)) * 1099511628211ull;
  };
  for (const auto& f : files) {
    if (std::filesystem::exists(f)) {
      mix(read_file(f));
      mix("\x01" "file-end");
    } else {
      mix("\x02" "no-file");
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

void save_rest_offset(const RestOffsetModel& m, const std::filesystem::path& path) {
  std::ostringstream out;
  out.precision(10);
  const Eigen::Index n = m.modes();
  const bool settling = m.settle_weights.size() > 0;
  out << "likeness-rest-offset " << (settling ? 2 : 1) << "\nmodes " << n << "\nmax_z " << m.max_z << "\nphoto_mean";
  for (Eigen::Index k = 0; k < n; ++k) out << ' ' << m.photo_mean[k];
  out << "\nphoto_sd";
  for (Eigen::Index k = 0; k < n; ++k) out << ' ' << m.photo_sd[k];
  out << "\nfitted_to " << (m.fitted_to.empty() ? "-" : m.fitted_to) << '\n';
  const auto block = [&](const char* key, const Eigen::MatrixXd& rows) {
    out << key << '\n';
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
      for (Eigen::Index k = 0; k < rows.cols(); ++k) out << (k ? " " : "") << rows(i, k);
      out << '\n';
    }
  };
  block("weights", m.weights);
  if (settling) block("settle_weights", m.settle_weights);
  save_text(path, out.str());
}

RestOffsetModel load_rest_offset(const std::filesystem::path& path) {
  Reader r(read_file(path), path.string());
  const int version = r.magic("likeness-rest-offset", 2);
  const long n = r.keyed("modes", 1, 136);
  RestOffsetModel m;
  const auto keyed_numbers = [&](const char* key, Eigen::VectorXd& out) {
    auto l = r.line(key);
    std::string word;
    if (!(l >> word) || word != key) r.fail(std::string("expected '") + key + " ...'");
    for (Eigen::Index k = 0; k < out.size(); ++k)
      if (!(l >> out[k]) || !std::isfinite(out[k]))
        r.fail(std::string("expected ") + std::to_string(out.size()) + " finite numbers after '" + key + "'");
    r.line_ends(l, std::to_string(out.size()) + " numbers after '" + key + "'");
  };
  Eigen::VectorXd z(1);
  keyed_numbers("max_z", z);
  if (!(z[0] > 0)) r.fail("max_z must be positive");
  m.max_z = z[0];
  m.photo_mean.resize(n);
  m.photo_sd.resize(n);
  keyed_numbers("photo_mean", m.photo_mean);
  keyed_numbers("photo_sd", m.photo_sd);
  for (long k = 0; k < n; ++k)
    if (!(m.photo_sd[k] > 0)) r.fail("photo_sd must be positive (mode " + std::to_string(k + 1) + ")");
  {
    auto l = r.line("fitted_to");
    std::string word;
    if (!(l >> word >> m.fitted_to) || word != "fitted_to")
      r.fail("expected 'fitted_to <fingerprint>' (a file from before the fingerprint: run `likeness train "
             "--stages rest` again, or evaluate with --rest photograph)");
    r.line_ends(l, "the fingerprint");
    if (m.fitted_to == "-") m.fitted_to.clear();
  }
  // A key line, then N + 1 rows of N numbers.
  const auto block = [&](const std::string& key) {
    if (r.line(key.c_str()).str() != key) r.fail("expected '" + key + "'");
    Eigen::MatrixXd rows(n + 1, n);
    const std::string what = "a row of " + key;
    for (long i = 0; i <= n; ++i) {
      Eigen::VectorXd row(n);
      r.numbers(row, what.c_str());
      rows.row(i) = row.transpose();
    }
    return rows;
  };
  m.weights = block("weights");
  if (version >= 2) m.settle_weights = block("settle_weights");  // the settling, after the weights
  r.expect_end("the " + std::to_string(n + 1) + (version >= 2 ? " rows of settle_weights" : " rows of weights"));
  return m;
}

}  // namespace likeness::train
