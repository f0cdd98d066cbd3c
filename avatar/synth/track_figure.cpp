#include "avatar/synth/track_figure.h"

#include <algorithm>
#include <string>
#include <vector>

#include "avatar/common/error.h"
#include "avatar/common/plot.h"
#include "avatar/speech/phone_export.h"

namespace likeness::synth {
namespace {

using plot::Anchor;

const std::vector<cv::Scalar>& series_colours() {
  static const std::vector<cv::Scalar> colours{plot::kBlue, plot::kOrange, plot::kGreen, plot::kRed, plot::kSky,
                                               plot::kBlack};
  return colours;
}

// A frame's value is drawn at its time f / fps: the time it is shown.
std::vector<double> frame_times(const MotionTrack& track) {
  std::vector<double> xs(size_t(track.frames()));
  for (size_t f = 0; f < xs.size(); ++f) xs[f] = double(f) / track.fps;
  return xs;
}

plot::Range value_range(std::span<const double> ys, double floor_extent) {
  double lo = ys.empty() ? 0.0 : *std::min_element(ys.begin(), ys.end());
  double hi = ys.empty() ? 0.0 : *std::max_element(ys.begin(), ys.end());
  if (hi - lo < floor_extent) hi = lo + floor_extent;
  const double pad = 0.1 * (hi - lo);
  return {lo - pad, hi + pad};
}

}  // namespace

cv::Mat draw_track_figure(const MotionTrack& track, std::span<const double> aperture, int modes_shown) {
  validate(track, "motion track");
  if (!aperture.empty() && aperture.size() != size_t(track.frames()))
    throw Error("track figure: " + std::to_string(aperture.size()) + " aperture values for " +
                std::to_string(track.frames()) + " frames");
  const bool with_aperture = !aperture.empty();
  const int modes = std::clamp(modes_shown, 0, track.modes());
  const double seconds = std::max(track.frames() / track.fps, track.timing.duration);
  const plot::Range time{0.0, std::max(seconds, 1e-3)};
  const std::vector<double> xs = frame_times(track);

  const int width = 1000, top = 50, mode_h = 220, aperture_h = with_aperture ? 150 : 0, gap = 40;
  const int band_y = top + mode_h + gap + (with_aperture ? aperture_h + gap : 0);
  cv::Mat canvas = plot::blank_canvas(width, band_y + 110);
  plot::put_text(canvas,
                 "Motion track: " + std::to_string(track.frames()) + " frames at " +
                     plot::tick_label(track.fps, 1.0) + " fps, " + std::to_string(track.timing.phones.size()) +
                     " phones",
                 {width / 2, 28}, Anchor::kCentre, 0.6);

  // Modes, with the blink weight shaded behind them (a blink explains a jump no phone does).
  double extent = 1e-6;
  for (int k = 0; k < modes; ++k) extent = std::max(extent, track.alphas.col(k).cwiseAbs().maxCoeff());
  plot::Chart chart(canvas, cv::Rect(90, top, 880, mode_h), time, {-1.1 * extent, 1.5 * extent});
  chart.axes("", "alpha_k", 10, 6);
  for (size_t f = 0; f < xs.size(); ++f)
    if (track.blink[f] > 0.5)
      chart.span(xs[f], xs[f] + 1.0 / track.fps, -1.1 * extent, 1.5 * extent, plot::kLightGrey, plot::kLightGrey);
  std::vector<plot::Chart::LegendEntry> legend;
  for (int k = 0; k < modes; ++k) {
    std::vector<double> ys(xs.size());
    for (size_t f = 0; f < ys.size(); ++f) ys[f] = track.alphas(Eigen::Index(f), k);
    const cv::Scalar colour = series_colours()[size_t(k) % series_colours().size()];
    chart.line(xs, ys, colour, 2);
    legend.push_back({"alpha_" + std::to_string(k + 1), colour});
  }
  legend.push_back({"blink (shaded)", plot::kGrey});
  chart.legend(legend, time.hi, 1.46 * extent, {Anchor::kRight, true});

  if (with_aperture) {
    plot::Chart lips(canvas, cv::Rect(90, top + mode_h + gap, 880, aperture_h), time, value_range(aperture, 0.05));
    lips.axes("", "lip aperture (IOD)", 10, 4);
    lips.line(xs, std::vector<double>(aperture.begin(), aperture.end()), plot::kRed, 2);
  }

  std::vector<plot::LabelledSpan> phones;
  for (const auto& p : track.timing.phones)
    phones.push_back({speech::phone_label(p), p.start, p.end, p.phone == "SIL"});
  plot::Chart band(canvas, cv::Rect(90, band_y, 880, 50), time, {0.0, 1.0});
  plot::draw_band(band, phones, 0.0, plot::kGreen);
  band.axes("time (s)", "", 10, 0);
  plot::put_text(canvas, "phones", {84, band_y + 30}, Anchor::kRight, 0.42);
  return canvas;
}

}  // namespace likeness::synth
