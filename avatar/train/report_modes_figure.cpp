// The modes as mesh displacement (report_figures.h): 2D, because the report is written on
// machines without a GPU and the motion has no depth component anyway (motion_stage.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "avatar/motion/landmark_map.h"
#include "avatar/common/plot.h"
#include "avatar/train/report_figures.h"

namespace likeness::train {
namespace {

constexpr int kPanelWidth = 320, kPanelHeight = 340, kColumns = 3;
constexpr double kLongestArrowPx = 30.0;

// The largest 1-2-5 factor (>= 1) that keeps the longest arrow within kLongestArrowPx.
double magnification(double longest_px) {
  if (!(longest_px > 0)) return 1.0;
  double best = 1.0;
  for (double decade = 1.0; decade <= 1e4; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade * longest_px <= kLongestArrowPx) best = m * decade;
  return best;
}

}  // namespace

cv::Mat draw_modes_figure(const mesh::Mesh& prototype, const motion::Basis& basis, const Eigen::VectorXd& amplitudes,
                          const Eigen::VectorXd& variance_share) {
  if (basis.vertex_count != prototype.vertex_count())
    throw Error("the motion basis has " + std::to_string(basis.vertex_count) + " vertices but the prototype mesh " +
                std::to_string(prototype.vertex_count()) + ": not this prototype's basis");
  const int modes = std::min<int>(int(basis.mode_count), int(amplitudes.size()));
  const int rows = (modes + kColumns - 1) / kColumns;
  cv::Mat canvas = plot::blank_canvas(kColumns * kPanelWidth, 40 + rows * kPanelHeight + 24);
  plot::put_text(canvas, "Each mode as displacement of the prototype mesh (arrows: a typical alpha_k, magnified as noted)",
                 {canvas.cols / 2, 26}, plot::Anchor::kCentre, 0.5);

  // One mesh-to-pixel map for every panel: the mesh's (x, y) bounds fitted with a margin, y up.
  float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
  for (const auto& p : prototype.positions) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double margin = 20, title_room = 34;
  const double px_per_unit = std::min((kPanelWidth - 2 * margin) / double(x1 - x0),
                                      (kPanelHeight - 2 * margin - title_room) / double(y1 - y0));
  const auto to_pixel = [&](double x, double y, cv::Point2d origin) {
    return cv::Point2d(origin.x + kPanelWidth / 2.0 + (x - 0.5 * (x0 + x1)) * px_per_unit,
                       origin.y + title_room + (kPanelHeight - title_room) / 2.0 - (y - 0.5 * (y0 + y1)) * px_per_unit);
  };
  const auto sub = [](cv::Point2d p) { return cv::Point(int(std::lround(p.x * 16)), int(std::lround(p.y * 16))); };

  for (int k = 0; k < modes; ++k) {
    const cv::Point2d origin((k % kColumns) * kPanelWidth, 40 + (k / kColumns) * kPanelHeight);
    for (const auto& t : prototype.triangles)
      for (int e = 0; e < 3; ++e) {
        const auto& a = prototype.positions[t[size_t(e)]];
        const auto& b = prototype.positions[t[size_t((e + 1) % 3)]];
        cv::line(canvas, sub(to_pixel(a.x, a.y, origin)), sub(to_pixel(b.x, b.y, origin)), plot::kLightGrey, 1,
                 cv::LINE_AA, 4);
      }
    // Displacements of the landmark vertices for this mode's amplitude, in mesh units.
    const float* field = basis.fields_xyz.data() + size_t(k) * basis.vertex_count * 3;
    std::vector<cv::Point2d> from, delta;
    double longest = 0.0;
    for (uint32_t v : motion::ibug68_to_prototype()) {
      const auto& p = prototype.positions[v];
      const cv::Point2d d(amplitudes[k] * field[3 * v], amplitudes[k] * field[3 * v + 1]);
      from.push_back(to_pixel(p.x, p.y, origin));
      delta.push_back(d);
      longest = std::max(longest, std::hypot(d.x, d.y));
    }
    const double gain = magnification(longest * px_per_unit);
    for (size_t i = 0; i < from.size(); ++i) {
      const cv::Point2d tip = from[i] + cv::Point2d(delta[i].x, -delta[i].y) * (px_per_unit * gain);
      cv::circle(canvas, sub(from[i]), 2 * 16, plot::kBlack, cv::FILLED, cv::LINE_AA, 4);
      if (cv::norm(tip - from[i]) >= 1.5) cv::arrowedLine(canvas, sub(from[i]), sub(tip), plot::kRed, 1, cv::LINE_AA, 4, 0.3);
    }
    char title[96];
    std::snprintf(title, sizeof title, "mode %d: %.1f%% of variance", k + 1,
                  k < variance_share.size() ? 100.0 * variance_share[k] : 0.0);
    plot::put_text(canvas, title, cv::Point(int(origin.x) + kPanelWidth / 2, int(origin.y) + 18), plot::Anchor::kCentre,
                   0.45);
    std::snprintf(title, sizeof title, "longest %.2f %s, arrows x%g", longest, prototype.units.c_str(), gain);
    plot::put_text(canvas, title, cv::Point(int(origin.x) + kPanelWidth / 2, int(origin.y) + 34), plot::Anchor::kCentre,
                   0.38, plot::kGrey);
    cv::rectangle(canvas, cv::Rect(int(origin.x), int(origin.y), kPanelWidth, kPanelHeight), plot::kLightGrey, 1);
  }
  plot::put_text(canvas, "Prototype mesh seen from the front (x right = subject's left, y up); mesh units "
                         + prototype.units + "; dots: the 68 landmark vertices",
                 {canvas.cols / 2, canvas.rows - 8}, plot::Anchor::kCentre, 0.38, plot::kGrey);
  return canvas;
}

}  // namespace likeness::train
