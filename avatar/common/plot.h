#pragma once
// A small chart helper for the training report's figures, drawn with OpenCV on a white 8-bit
// BGR image: a plot rectangle mapping data (x, y up) to pixels, axes with 1-2-5 ticks, lines,
// markers, bars, vertical rules and shaded spans, labels and a legend. Nothing here knows about
// faces or HMMs (report_figures.h does). Only Hershey fonts are used, so a figure depends on the
// inputs alone: no system fonts, no timestamps.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace likeness::plot {

// BGR colours shared by the figures (a colour-blind-safe set: Okabe and Ito).
inline const cv::Scalar kBlack{0, 0, 0}, kGrey{160, 160, 160}, kLightGrey{225, 225, 225},
    kBlue{178, 114, 0}, kOrange{0, 159, 230}, kGreen{115, 158, 0}, kRed{0, 94, 213}, kSky{233, 180, 86};

struct Range {
  double lo = 0.0, hi = 1.0;
};

// Tick positions at a 1, 2 or 5 times power-of-ten step covering [lo, hi] with about `target`
// ticks; the step is returned through `step` when given (for the labels' decimals).
std::vector<double> nice_ticks(double lo, double hi, int target, double* step = nullptr);

// A number with as many decimals as `step` needs ("0.25" for step 0.05, "80" for step 10).
std::string tick_label(double value, double step);

cv::Mat blank_canvas(int width, int height);

enum class Anchor { kLeft, kCentre, kRight };

// Text with its baseline at `at.y`; x anchored as asked. Scale 0.45 is the figures' body size.
void put_text(cv::Mat& canvas, const std::string& text, cv::Point at, Anchor anchor = Anchor::kLeft,
              double scale = 0.45, const cv::Scalar& colour = kBlack);
// Text turned 90 degrees anticlockwise (a y-axis label), centred on `centre`.
void put_vertical_text(cv::Mat& canvas, const std::string& text, cv::Point centre, double scale = 0.45);
int text_width(const std::string& text, double scale = 0.45);

class Chart {
 public:
  // `area` is the plot rectangle in the canvas; x and y are the data ranges it shows.
  Chart(cv::Mat& canvas, cv::Rect area, Range x, Range y);

  cv::Point pixel(double x, double y) const;
  const cv::Rect& area() const { return area_; }

  // Frame, ticks with labels (x ticks at `x_ticks` when given, e.g. integer mode numbers) and
  // the axis labels; light grid lines at the y ticks.
  void axes(const std::string& x_label, const std::string& y_label, int x_tick_count = 8, int y_tick_count = 6,
            std::span<const double> x_ticks = {});
  void line(std::span<const double> xs, std::span<const double> ys, const cv::Scalar& colour, int thickness = 2);
  void markers(std::span<const double> xs, std::span<const double> ys, const cv::Scalar& colour, int radius = 3);
  // Bars from y = 0 (or the range's bottom, whichever is higher), `width` in data units.
  void bars(std::span<const double> xs, std::span<const double> heights, double width, const cv::Scalar& colour);
  void vertical_rule(double x, const cv::Scalar& colour, bool dashed);
  // A filled rectangle in data coordinates with an outline, clipped to the plot area.
  void span(double x0, double x1, double y0, double y1, const cv::Scalar& fill, const cv::Scalar& outline);
  void label(double x, double y, const std::string& text, Anchor anchor = Anchor::kCentre, double scale = 0.45,
             const cv::Scalar& colour = kBlack);

  struct LegendEntry {
    std::string name;
    cv::Scalar colour;
  };
  struct LegendStyle {
    Anchor anchor = Anchor::kLeft;  // which edge of the box x names
    bool in_row = false;            // entries side by side instead of one per line
  };
  // A boxed legend whose top edge is at data y and whose left / centre / right is at data x:
  // the caller knows where its data leaves room.
  void legend(std::span<const LegendEntry> entries, double x, double y, LegendStyle style);

 private:
  cv::Mat& canvas_;
  cv::Rect area_;
  Range x_, y_;
};

// A labelled span along x, e.g. a word or a phone over time (fractions allowed).
struct LabelledSpan {
  std::string label;
  double first = 0.0, end = 0.0;
  bool silence = false;  // drawn muted and without a label colour
};

// A row of spans between data y = row + 0.1 and row + 0.9, alternating `fill` and sky blue,
// each labelled at the largest of three text sizes that fits inside it (none if none fits).
void draw_band(Chart& chart, std::span<const LabelledSpan> spans, double row, const cv::Scalar& fill);

// Encodes a PNG and writes it atomically; throws likeness::Error naming the path on failure.
void save_png(const cv::Mat& image, const std::filesystem::path& path);

}  // namespace likeness::plot
