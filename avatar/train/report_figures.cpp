#include "avatar/train/report_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "avatar/common/plot.h"
#include "avatar/train/report_logs.h"

namespace likeness::train {
namespace {

using plot::Anchor;

const std::vector<cv::Scalar>& series_colours() {
  static const std::vector<cv::Scalar> colours{plot::kBlue, plot::kOrange, plot::kGreen, plot::kRed, plot::kSky};
  return colours;
}

std::string fixed(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// A data range with a margin of `pad` of its extent on both sides (and a unit extent when flat).
plot::Range padded(double lo, double hi, double pad) {
  if (!(hi > lo)) return {lo - 0.5, hi + 0.5};
  const double m = (hi - lo) * pad;
  return {lo - m, hi + m};
}

}  // namespace

cv::Mat draw_variance_figure(const Eigen::VectorXd& variances, double total_variance) {
  cv::Mat canvas = plot::blank_canvas(760, 440);
  const int n = int(variances.size());
  std::vector<double> xs, share, cumulative;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double s = total_variance > 0 ? 100.0 * variances[k] / total_variance : 0.0;
    sum += s;
    xs.push_back(k + 1);
    share.push_back(s);
    cumulative.push_back(sum);
  }
  plot::put_text(canvas, "Displacement variance explained per mode", {380, 28}, Anchor::kCentre, 0.6);
  plot::Chart chart(canvas, cv::Rect(90, 50, 640, 320), {0.4, n + 0.6}, {0.0, 100.0});
  chart.axes("mode k", "% of the displacement variance", 8, 5, xs);
  chart.bars(xs, share, 0.6, plot::kBlue);
  chart.line(xs, cumulative, plot::kOrange, 2);
  chart.markers(xs, cumulative, plot::kOrange, 4);
  for (int k = 0; k < n; ++k) {
    chart.label(xs[size_t(k)], cumulative[size_t(k)] + 3.0, fixed(cumulative[size_t(k)], 1), Anchor::kCentre, 0.38);
    if (share[size_t(k)] > 6.0)
      chart.label(xs[size_t(k)], share[size_t(k)] - 5.0, fixed(share[size_t(k)], 1), Anchor::kCentre, 0.38,
                  cv::Scalar(255, 255, 255));
  }
  const std::vector<plot::Chart::LegendEntry> legend{{"this mode", plot::kBlue}, {"modes 1..k (cumulative)", plot::kOrange}};
  chart.legend(legend, n + 0.5, 62.0, {Anchor::kRight, false});  // below the cumulative line, above the bars
  return canvas;
}

cv::Mat draw_likelihood_figure(const std::vector<PassLog>& passes, double dev_monophone_ll, double dev_tied_ll) {
  cv::Mat canvas = plot::blank_canvas(900, 460);
  plot::put_text(canvas, "Log-likelihood per frame of each re-estimation pass", {450, 28}, Anchor::kCentre, 0.6);
  // Stages in order of appearance, each with its passes' x positions (1-based pass numbers).
  struct Stage {
    std::string name;
    std::vector<double> xs, ys;
  };
  std::vector<Stage> stages;
  double lo = 1e300, hi = -1e300;
  for (size_t i = 0; i < passes.size(); ++i) {
    const std::string name = pass_stage(passes[i].step);
    if (stages.empty() || stages.back().name != name) stages.push_back({name, {}, {}});
    stages.back().xs.push_back(double(i + 1));
    stages.back().ys.push_back(passes[i].log_likelihood_per_frame);
    lo = std::min(lo, passes[i].log_likelihood_per_frame);
    hi = std::max(hi, passes[i].log_likelihood_per_frame);
  }
  // Dev scores are drawn where their set was final: the last monophone+align and tied passes.
  std::vector<double> dev_x, dev_y;
  for (const auto& s : stages) {
    const bool mono = s.name == "monophone+align", tied = s.name == "tied";
    if (!mono && !tied) continue;
    dev_x.push_back(s.xs.back());
    dev_y.push_back(mono ? dev_monophone_ll : dev_tied_ll);
    lo = std::min(lo, dev_y.back());
    hi = std::max(hi, dev_y.back());
  }
  if (passes.empty()) lo = 0.0, hi = 1.0;
  const plot::Range y = padded(lo, hi, 0.12);
  plot::Chart chart(canvas, cv::Rect(90, 70, 780, 310), {0.5, double(passes.size()) + 0.5}, y);
  std::vector<double> ticks;
  for (size_t i = 1; i <= passes.size(); ++i) ticks.push_back(double(i));
  chart.axes("re-estimation pass (in training order)", "log-likelihood per frame", 8, 6, ticks);
  // Stages are named above their passes and dev scores beside their squares: no legend to hide
  // a point behind.
  for (size_t s = 0; s < stages.size(); ++s) {
    const cv::Scalar colour = series_colours()[s % series_colours().size()];
    if (s > 0) chart.vertical_rule(stages[s].xs.front() - 0.5, plot::kGrey, true);
    chart.line(stages[s].xs, stages[s].ys, colour, 2);
    chart.markers(stages[s].xs, stages[s].ys, colour, 4);
    const double middle = 0.5 * (stages[s].xs.front() + stages[s].xs.back());
    plot::put_text(canvas, stages[s].name, {chart.pixel(middle, y.hi).x, 62}, Anchor::kCentre, 0.42);
  }
  for (size_t i = 0; i < dev_x.size(); ++i) {
    const cv::Point p = chart.pixel(dev_x[i], dev_y[i]);
    cv::rectangle(canvas, cv::Rect(p.x - 5, p.y - 5, 11, 11), plot::kBlack, 2);
    plot::put_text(canvas, "dev clips " + fixed(dev_y[i], 2), {p.x, p.y + 22}, Anchor::kCentre, 0.38);
  }
  return canvas;
}

cv::Mat draw_alpha_figure(const std::string& clip_id, const Eigen::MatrixXd& alphas, int modes_shown,
                          const std::vector<FrameSpan>& words, const std::vector<FrameSpan>& phones) {
  cv::Mat canvas = plot::blank_canvas(1000, 560);
  const int modes = std::min<int>(modes_shown, int(alphas.cols()));
  const double frames = double(alphas.rows());
  plot::put_text(canvas, "Clip " + clip_id + ": alpha_t of modes 1-" + std::to_string(modes) +
                             ", its words and its phones", {500, 28}, Anchor::kCentre, 0.6);
  const double extent = std::max(1e-6, alphas.leftCols(modes).cwiseAbs().maxCoeff());
  // Headroom above the data for the legend, so that it never hides a line.
  plot::Chart top(canvas, cv::Rect(90, 50, 880, 300), {0.0, frames}, {-1.1 * extent, 1.5 * extent});
  top.axes("", "alpha_k (per unit of mode k)", 10, 6);
  for (const auto& w : words)
    if (!w.silence) top.vertical_rule(w.first, plot::kGrey, true);
  std::vector<double> xs(size_t(alphas.rows()));
  for (size_t f = 0; f < xs.size(); ++f) xs[f] = double(f) + 0.5;  // a frame's value at its centre
  std::vector<plot::Chart::LegendEntry> legend;
  for (int k = 0; k < modes; ++k) {
    std::vector<double> ys(xs.size());
    for (size_t f = 0; f < ys.size(); ++f) ys[f] = alphas(Eigen::Index(f), k);
    const cv::Scalar colour = series_colours()[size_t(k) % series_colours().size()];
    top.line(xs, ys, colour, 2);
    legend.push_back({"alpha_" + std::to_string(k + 1), colour});
  }
  top.legend(legend, frames - 0.5, 1.46 * extent, {Anchor::kRight, true});

  plot::Chart bands(canvas, cv::Rect(90, 380, 880, 110), {0.0, frames}, {0.0, 2.0});
  plot::draw_band(bands, words, 1.0, plot::kOrange);
  plot::draw_band(bands, phones, 0.0, plot::kGreen);
  bands.axes("frame (25 per second)", "", 10, 0);
  plot::put_text(canvas, "words", {84, 410}, Anchor::kRight, 0.42);
  plot::put_text(canvas, "(align file)", {84, 426}, Anchor::kRight, 0.34);
  plot::put_text(canvas, "phones", {84, 465}, Anchor::kRight, 0.42);
  plot::put_text(canvas, "(alignment)", {84, 481}, Anchor::kRight, 0.34);
  return canvas;
}

}  // namespace likeness::train
