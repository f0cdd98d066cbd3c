#include "avatar/synth/mlpg.h"

#include <algorithm>
#include <cassert>

#include "avatar/synth/band_cholesky.h"

namespace likeness::synth {
namespace {

void merge(WindowRow& row) {
  std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  WindowRow out;
  for (const auto& [frame, coefficient] : row) {
    if (!out.empty() && out.back().first == frame)
      out.back().second += coefficient;
    else
      out.emplace_back(frame, coefficient);
  }
  row = std::move(out);
}

double dot(const WindowRow& row, const Eigen::VectorXd& c) {
  double s = 0.0;
  for (const auto& [frame, coefficient] : row) s += coefficient * c[frame];
  return s;
}

}  // namespace

std::vector<WindowRow> delta_window(Eigen::Index frames, int window) {
  assert(window >= 1 && frames >= 0);
  double denominator = 0.0;
  for (int k = 1; k <= window; ++k) denominator += 2.0 * k * k;
  const auto clamp = [&](Eigen::Index t) { return std::clamp<Eigen::Index>(t, 0, frames - 1); };
  std::vector<WindowRow> rows(static_cast<size_t>(frames));
  for (Eigen::Index t = 0; t < frames; ++t) {
    WindowRow& row = rows[static_cast<size_t>(t)];
    for (int k = 1; k <= window; ++k) {
      row.emplace_back(clamp(t + k), k / denominator);
      row.emplace_back(clamp(t - k), -k / denominator);
    }
    merge(row);
  }
  return rows;
}

std::vector<WindowRow> compose(const std::vector<WindowRow>& outer, const std::vector<WindowRow>& inner) {
  std::vector<WindowRow> rows(outer.size());
  for (size_t t = 0; t < outer.size(); ++t) {
    for (const auto& [middle, a] : outer[t])
      for (const auto& [frame, b] : inner[static_cast<size_t>(middle)]) rows[t].emplace_back(frame, a * b);
    merge(rows[t]);
  }
  return rows;
}

std::vector<WindowRow> second_difference(Eigen::Index frames) {
  const auto clamp = [&](Eigen::Index t) { return std::clamp<Eigen::Index>(t, 0, frames - 1); };
  std::vector<WindowRow> rows(static_cast<size_t>(frames));
  for (Eigen::Index t = 0; t < frames; ++t) {
    WindowRow& row = rows[static_cast<size_t>(t)];
    row = {{clamp(t + 1), 1.0}, {t, -2.0}, {clamp(t - 1), 1.0}};
    merge(row);
  }
  return rows;
}

Windows make_windows(Eigen::Index frames, int window, double spline_weight) {
  assert(window >= 1 && spline_weight >= 0.0);
  Windows out;
  out.delta = delta_window(frames, window);
  out.delta_delta = compose(out.delta, out.delta);
  out.spline = second_difference(frames);
  out.spline_weight = spline_weight;
  out.bandwidth = 4 * static_cast<Eigen::Index>(window);
  return out;
}

Eigen::MatrixXd apply_windows(const Eigen::VectorXd& statics, const Windows& windows) {
  const Eigen::Index frames = statics.size();
  assert(windows.delta.size() == static_cast<size_t>(frames));
  Eigen::MatrixXd out(frames, 3);
  for (Eigen::Index t = 0; t < frames; ++t) {
    out(t, kStatic) = statics[t];
    out(t, kDelta) = dot(windows.delta[static_cast<size_t>(t)], statics);
    out(t, kDeltaDelta) = dot(windows.delta_delta[static_cast<size_t>(t)], statics);
  }
  return out;
}

Eigen::VectorXd mlpg(const Eigen::MatrixXd& means, const Eigen::MatrixXd& precisions, const Windows& windows) {
  const Eigen::Index frames = means.rows();
  assert(means.cols() == 3 && precisions.rows() == frames && precisions.cols() == 3);
  assert(windows.delta.size() == static_cast<size_t>(frames) && windows.delta_delta.size() == windows.delta.size() &&
         windows.spline.size() == windows.delta.size() && windows.bandwidth >= 2);
  assert((precisions.array() >= 0.0).all() && (precisions.col(kStatic).array() > 0.0).all());
  if (frames == 0) return Eigen::VectorXd();
  SymmetricBand a(frames, windows.bandwidth);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(frames);
  // Each observation row r with precision p adds p r r^T to A and p mu r to b.
  const auto add = [&](const WindowRow& row, double precision, double mean) {
    if (precision == 0.0) return;
    for (const auto& [i, ci] : row) {
      b[i] += precision * mean * ci;
      for (const auto& [j, cj] : row)
        if (j <= i) a.at(i, j) += precision * ci * cj;
    }
  };
  for (Eigen::Index t = 0; t < frames; ++t) {
    const size_t row = static_cast<size_t>(t);
    a.at(t, t) += precisions(t, kStatic);
    b[t] += precisions(t, kStatic) * means(t, kStatic);
    add(windows.delta[row], precisions(t, kDelta), means(t, kDelta));
    add(windows.delta_delta[row], precisions(t, kDeltaDelta), means(t, kDeltaDelta));
    add(windows.spline[row], windows.spline_weight * precisions(t, kDeltaDelta), means(t, kDeltaDelta));
  }
  return solve_band_spd(a, b);
}

}  // namespace likeness::synth
