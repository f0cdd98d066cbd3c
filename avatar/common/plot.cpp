#include "avatar/common/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::plot {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Lines are anti-aliased; 4 bits of sub-pixel precision keep thin slanted lines smooth.
constexpr int kShift = 4;
cv::Point fine(cv::Point2d p) { return {int(std::lround(p.x * 16)), int(std::lround(p.y * 16))}; }

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target, double* step_out) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  if (step_out) *step_out = step;
  // Half a thousandth of a step of slack so that ticks on the ends survive rounding.
  for (double t = std::ceil(lo / step - 1e-3) * step; t <= hi + 1e-3 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-9 * step ? 0.0 : t);
  return ticks;
}

std::string tick_label(double value, double step) {
  const int decimals = step > 0 ? std::max(0, int(std::ceil(-std::log10(step) - 1e-9))) : 2;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

cv::Mat blank_canvas(int width, int height) { return cv::Mat(height, width, CV_8UC3, cv::Scalar(255, 255, 255)); }

int text_width(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline).width;
}

void put_text(cv::Mat& canvas, const std::string& text, cv::Point at, Anchor anchor, double scale,
              const cv::Scalar& colour) {
  const int w = text_width(text, scale);
  if (anchor == Anchor::kCentre) at.x -= w / 2;
  if (anchor == Anchor::kRight) at.x -= w;
  cv::putText(canvas, text, at, kFont, scale, colour, 1, cv::LINE_AA);
}

void put_vertical_text(cv::Mat& canvas, const std::string& text, cv::Point centre, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::Mat strip = blank_canvas(size.width + 4, size.height + baseline + 4);
  cv::putText(strip, text, {2, size.height + 2}, kFont, scale, kBlack, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect where(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows);
  where &= cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (where.empty()) return;
  // Darker wins: the strip's white background leaves what is already drawn untouched.
  cv::Mat target = canvas(where);
  cv::min(target, turned(cv::Rect(where.x - (centre.x - turned.cols / 2), where.y - (centre.y - turned.rows / 2),
                                  where.width, where.height)),
          target);
}

Chart::Chart(cv::Mat& canvas, cv::Rect area, Range x, Range y) : canvas_(canvas), area_(area), x_(x), y_(y) {
  if (!(x_.hi > x_.lo)) x_.hi = x_.lo + 1.0;
  if (!(y_.hi > y_.lo)) y_.hi = y_.lo + 1.0;
}

cv::Point Chart::pixel(double x, double y) const {
  const double px = area_.x + (x - x_.lo) / (x_.hi - x_.lo) * area_.width;
  const double py = area_.y + area_.height - (y - y_.lo) / (y_.hi - y_.lo) * area_.height;
  return {int(std::lround(px)), int(std::lround(py))};
}

void Chart::axes(const std::string& x_label, const std::string& y_label, int x_tick_count, int y_tick_count,
                 std::span<const double> x_ticks) {
  double y_step = 1.0;
  for (double t : nice_ticks(y_.lo, y_.hi, y_tick_count, &y_step)) {
    const cv::Point p = pixel(x_.lo, t);
    cv::line(canvas_, p, {area_.x + area_.width, p.y}, kLightGrey, 1);
    cv::line(canvas_, {p.x - 4, p.y}, p, kBlack, 1);
    put_text(canvas_, tick_label(t, y_step), {p.x - 7, p.y + 5}, Anchor::kRight, 0.4);
  }
  double x_step = 1.0;
  std::vector<double> xs(x_ticks.begin(), x_ticks.end());
  if (xs.empty()) xs = nice_ticks(x_.lo, x_.hi, x_tick_count, &x_step);
  for (double t : xs) {
    const cv::Point p = pixel(t, y_.lo);
    cv::line(canvas_, p, {p.x, p.y + 4}, kBlack, 1);
    put_text(canvas_, tick_label(t, x_step), {p.x, p.y + 18}, Anchor::kCentre, 0.4);
  }
  cv::rectangle(canvas_, area_, kBlack, 1);
  put_text(canvas_, x_label, {area_.x + area_.width / 2, area_.y + area_.height + 38}, Anchor::kCentre);
  if (!y_label.empty()) put_vertical_text(canvas_, y_label, {area_.x - 52, area_.y + area_.height / 2});
}

void Chart::line(std::span<const double> xs, std::span<const double> ys, const cv::Scalar& colour, int thickness) {
  const size_t n = std::min(xs.size(), ys.size());
  for (size_t i = 1; i < n; ++i)
    cv::line(canvas_, fine(pixel(xs[i - 1], ys[i - 1])), fine(pixel(xs[i], ys[i])), colour, thickness, cv::LINE_AA,
             kShift);
}

void Chart::markers(std::span<const double> xs, std::span<const double> ys, const cv::Scalar& colour, int radius) {
  for (size_t i = 0; i < std::min(xs.size(), ys.size()); ++i)
    cv::circle(canvas_, pixel(xs[i], ys[i]), radius, colour, cv::FILLED, cv::LINE_AA);
}

void Chart::bars(std::span<const double> xs, std::span<const double> heights, double width, const cv::Scalar& colour) {
  const double base = std::max(0.0, y_.lo);
  for (size_t i = 0; i < std::min(xs.size(), heights.size()); ++i) {
    const cv::Point a = pixel(xs[i] - width / 2, base), b = pixel(xs[i] + width / 2, heights[i]);
    cv::rectangle(canvas_, cv::Rect(a, b), colour, cv::FILLED);
  }
}

void Chart::vertical_rule(double x, const cv::Scalar& colour, bool dashed) {
  const cv::Point top = pixel(x, y_.hi), bottom = pixel(x, y_.lo);
  if (!dashed) {
    cv::line(canvas_, top, bottom, colour, 1);
    return;
  }
  for (int y = top.y; y < bottom.y; y += 8) cv::line(canvas_, {top.x, y}, {top.x, std::min(y + 4, bottom.y)}, colour, 1);
}

void Chart::span(double x0, double x1, double y0, double y1, const cv::Scalar& fill, const cv::Scalar& outline) {
  cv::Rect r(pixel(x0, y1), pixel(x1, y0));
  r &= area_;
  if (r.empty()) return;
  cv::rectangle(canvas_, r, fill, cv::FILLED);
  cv::rectangle(canvas_, r, outline, 1);
}

void Chart::label(double x, double y, const std::string& text, Anchor anchor, double scale, const cv::Scalar& colour) {
  put_text(canvas_, text, pixel(x, y), anchor, scale, colour);
}

void Chart::legend(std::span<const LegendEntry> entries, double x, double y, LegendStyle style) {
  if (entries.empty()) return;
  constexpr int kSwatch = 32, kGap = 16, kRow = 18;
  std::vector<int> widths;
  for (const auto& e : entries) widths.push_back(kSwatch + text_width(e.name, 0.4));
  int width = 0;
  for (int w : widths) width = style.in_row ? width + w + kGap : std::max(width, w + kGap);
  const int height = style.in_row ? 8 + kRow : 8 + kRow * int(entries.size());
  cv::Point corner = pixel(x, y);
  if (style.anchor == Anchor::kCentre) corner.x -= width / 2;
  if (style.anchor == Anchor::kRight) corner.x -= width;
  const cv::Rect box(corner.x, corner.y, width, height);
  cv::rectangle(canvas_, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(canvas_, box, kGrey, 1);
  int left = box.x + 6, baseline = box.y + 16;
  for (size_t i = 0; i < entries.size(); ++i) {
    cv::line(canvas_, {left, baseline - 4}, {left + 20, baseline - 4}, entries[i].colour, 3);
    put_text(canvas_, entries[i].name, {left + 26, baseline}, Anchor::kLeft, 0.4);
    if (style.in_row)
      left += widths[i] + kGap;
    else
      baseline += kRow;
  }
}

void save_png(const cv::Mat& image, const std::filesystem::path& path) {
  std::vector<unsigned char> bytes;
  if (image.empty() || !cv::imencode(".png", image, bytes)) throw Error("cannot encode '" + path.string() + "' as PNG");
  write_bytes_atomically(path, bytes);
}

void draw_band(Chart& chart, std::span<const LabelledSpan> spans, double row, const cv::Scalar& fill) {
  bool alternate = false;
  for (const auto& s : spans) {
    const cv::Scalar colour = s.silence ? kLightGrey : (alternate ? fill : kSky);
    if (!s.silence) alternate = !alternate;
    chart.span(s.first, s.end, row + 0.1, row + 0.9, colour, kGrey);
    const int room = chart.pixel(s.end, 0).x - chart.pixel(s.first, 0).x - 2;
    for (double scale : {0.42, 0.34, 0.28})
      if (text_width(s.label, scale) <= room) {
        chart.label(0.5 * (s.first + s.end), row + 0.35, s.label, Anchor::kCentre, scale);
        break;
      }
  }
}

}  // namespace likeness::plot
