#include "calib/decoder.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

void check_frames(const std::vector<cv::Mat>& frames, const GrayCode& code) {
  if (int(frames.size()) != code.frame_count())
    throw Error("decode: expected " + std::to_string(code.frame_count()) + " frames for a " + std::to_string(code.width) +
                "x" + std::to_string(code.height) + " projector, got " + std::to_string(frames.size()));
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].empty() || frames[i].type() != CV_8U || frames[i].size() != frames[0].size())
      throw Error("decode: frame " + std::to_string(i) + " is empty, not 8-bit grey or not the size of frame 0");
  }
}

// Integer code of one axis at (x, y); -1 if a required bit is uncertain or the code is too big.
int decode_axis(const std::vector<cv::Mat>& frames, int first_frame, int bits, int limit, int x, int y, double contrast,
                const DecodeOptions& o, float& weakest, bool& had_uncertain) {
  const double threshold = std::max(o.min_bit_difference, o.bit_relative * contrast);
  uint32_t gray = 0;
  for (int b = 0; b < bits; ++b) {
    const int p = frames[size_t(first_frame + 2 * b)].at<uint8_t>(y, x);
    const int q = frames[size_t(first_frame + 2 * b + 1)].at<uint8_t>(y, x);
    const int d = p - q;
    const bool lsb = b >= bits - o.uncertain_lsbs;
    if (std::abs(d) < threshold) {
      if (!lsb) return -1;
      had_uncertain = true;
    } else if (!lsb) {
      weakest = std::min(weakest, float(std::abs(d) / contrast));
    }
    gray = (gray << 1) | (d > 0 ? 1u : 0u);
  }
  const uint32_t value = GrayCode::from_gray(gray);
  return value < uint32_t(limit) ? int(value) : -1;
}

// Drops codes that fewer than half of their valid neighbours agree with.
// Rows run in parallel (OpenCV's thread pool): each reads the untouched copy and writes its own row.
int drop_outliers(cv::Mat& codes, int radius, double tolerance) {
  const cv::Mat in = codes.clone();
  std::vector<int> dropped_in_row(size_t(in.rows), 0);
  cv::parallel_for_(cv::Range(0, in.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      int dropped = 0;
      for (int x = 0; x < in.cols; ++x) {
        const float c = in.at<float>(y, x);
        if (std::isnan(c)) continue;
        int agree = 0, total = 0;
        for (int j = std::max(0, y - radius); j <= std::min(in.rows - 1, y + radius); ++j) {
          const float* row = in.ptr<float>(j);
          for (int i = std::max(0, x - radius); i <= std::min(in.cols - 1, x + radius); ++i) {
            if (std::isnan(row[i]) || (i == x && j == y)) continue;
            ++total;
            if (std::abs(row[i] - c) <= tolerance) ++agree;
          }
        }
        if (total < 4 || 2 * agree < total) { codes.at<float>(y, x) = kNan; ++dropped; }
      }
      dropped_in_row[size_t(y)] = dropped;
    }
  });
  int dropped = 0;
  for (int d : dropped_in_row) dropped += d;
  return dropped;
}

// Least-squares plane v = a + b x + c y over the valid codes of each (2r+1)^2 window, evaluated
// at the window's centre. The window sums (count, x, y, xx, xy, yy, v, vx, vy, vv) slide: per row
// band, column sums over the window's rows move down one row at a time, and a running sum moves
// them along the row. Every term is an integer (pixel coordinates, integer codes), so the running
// sums are exact in double and never drift. Row bands run in parallel. (Full-image box filters of
// ten products cost 0.9 s at 1280x960, most of it allocating and touching 200 MB per axis.)
// Returns the residual RMS.
double fit_planes(const cv::Mat& codes, int radius, cv::Mat& out) {
  constexpr int kTerms = 10;
  using Sums = std::array<double, kTerms>;
  const int w = codes.cols, h = codes.rows;
  const int side = 2 * radius + 1;
  out = cv::Mat(h, w, CV_32F, cv::Scalar(kNan));
  const double min_count = 0.5 * side * side;
  std::vector<double> row_sum_sq(size_t(h), 0.0), row_count(size_t(h), 0.0);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    std::vector<Sums> column(size_t(w), Sums{});
    const auto add_row = [&](int j, double sign) {
      if (j < 0 || j >= h) return;
      const float* c = codes.ptr<float>(j);
      const double y = j;
      for (int x = 0; x < w; ++x) {
        if (std::isnan(c[x])) continue;
        const double v = c[x], X = x;
        Sums& t = column[size_t(x)];
        t[0] += sign; t[1] += sign * X; t[2] += sign * y; t[3] += sign * X * X; t[4] += sign * X * y;
        t[5] += sign * y * y; t[6] += sign * v; t[7] += sign * v * X; t[8] += sign * v * y; t[9] += sign * v * v;
      }
    };
    for (int j = rows.start - radius; j <= rows.start + radius; ++j) add_row(j, 1.0);
    for (int y = rows.start; y < rows.end; ++y) {
      if (y > rows.start) {
        add_row(y + radius, 1.0);
        add_row(y - radius - 1, -1.0);
      }
      Sums s{};
      const auto accumulate = [&](int x, double sign) {
        if (x < 0 || x >= w) return;
        for (int k = 0; k < kTerms; ++k) s[size_t(k)] += sign * column[size_t(x)][size_t(k)];
      };
      for (int x = 0; x <= radius; ++x) accumulate(x, 1.0);
      const float* c = codes.ptr<float>(y);
      double sum_sq = 0, count = 0;
      for (int x = 0; x < w; ++x) {
        if (x > 0) {
          accumulate(x + radius, 1.0);
          accumulate(x - radius - 1, -1.0);
        }
        if (std::isnan(c[x])) continue;
        const double n = s[0];
        if (n < min_count) continue;
        // Centred sums (coordinates relative to the window's centre keep the equations scaled).
        const double Sx = s[1] - x * n, Sy = s[2] - y * n;
        const double Sxx = s[3] - 2.0 * x * s[1] + double(x) * x * n;
        const double Syy = s[5] - 2.0 * y * s[2] + double(y) * y * n;
        const double Sxy = s[4] - x * s[2] - y * s[1] + double(x) * y * n;
        const double Sv = s[6];
        const double Svx = s[7] - x * Sv, Svy = s[8] - y * Sv;
        // The symmetric 3x3 normal equations by Cramer's rule; a singular window (collinear
        // valid pixels) is skipped.
        const double c00 = Sxx * Syy - Sxy * Sxy, c01 = Sy * Sxy - Sx * Syy, c02 = Sx * Sxy - Sy * Sxx;
        const double det = n * c00 + Sx * c01 + Sy * c02;
        if (!(std::abs(det) > 1e-9 * n * std::max(Sxx, 1.0) * std::max(Syy, 1.0))) continue;
        const double c11 = n * Syy - Sy * Sy, c12 = Sx * Sy - n * Sxy, c22 = n * Sxx - Sx * Sx;
        const double a = (c00 * Sv + c01 * Svx + c02 * Svy) / det;
        const double b = (c01 * Sv + c11 * Svx + c12 * Svy) / det;
        const double cc = (c02 * Sv + c12 * Svx + c22 * Svy) / det;
        out.at<float>(y, x) = float(a);
        // Residual sum of squares of the window: sum v^2 - abc . rhs.
        const double rss = s[9] - (a * Sv + b * Svx + cc * Svy);
        if (rss > 0 && n > 3) { sum_sq += rss / (n - 3); count += 1; }
      }
      row_sum_sq[size_t(y)] = sum_sq;
      row_count[size_t(y)] = count;
    }
  });
  double sum_sq = 0, count = 0;
  for (int y = 0; y < h; ++y) { sum_sq += row_sum_sq[size_t(y)]; count += row_count[size_t(y)]; }
  return count > 0 ? std::sqrt(sum_sq / count) : 0.0;
}

}  // namespace

DecodeResult decode_gray_code(const std::vector<cv::Mat>& frames, const GrayCode& code, const DecodeOptions& o) {
  check_frames(frames, code);
  const cv::Mat& white = frames[0];
  const cv::Mat& black = frames[1];
  const int w = white.cols, h = white.rows;
  DecodeResult r;
  r.lit = cv::Mat::zeros(h, w, CV_8U);
  r.integer = cv::Mat(h, w, CV_32SC2, cv::Scalar(-1, -1));
  r.confidence = cv::Mat::zeros(h, w, CV_32F);
  cv::Mat cx(h, w, CV_32F, cv::Scalar(kNan)), cy(h, w, CV_32F, cv::Scalar(kNan));
  // Rows in parallel; each row keeps its own counts, summed afterwards.
  std::vector<int> row_lit(size_t(h), 0), row_saturated(size_t(h), 0), row_uncertain(size_t(h), 0);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y)
      for (int x = 0; x < w; ++x) {
        const double contrast = double(white.at<uint8_t>(y, x)) - double(black.at<uint8_t>(y, x));
        if (contrast < o.min_contrast) continue;
        r.lit.at<uint8_t>(y, x) = 255;
        ++row_lit[size_t(y)];
        if (white.at<uint8_t>(y, x) >= 254) ++row_saturated[size_t(y)];
        float weakest = 1e9f;
        bool uncertain = false;
        const int u = decode_axis(frames, code.column_frame(0), code.column_bits(), code.width, x, y, contrast, o, weakest, uncertain);
        if (u < 0) continue;
        const int v = decode_axis(frames, code.row_frame(0), code.row_bits(), code.height, x, y, contrast, o, weakest, uncertain);
        if (v < 0) continue;
        r.integer.at<cv::Vec2i>(y, x) = cv::Vec2i(u, v);
        r.confidence.at<float>(y, x) = weakest > 1e8f ? 1.0f : weakest;
        cx.at<float>(y, x) = float(u);
        cy.at<float>(y, x) = float(v);
        if (uncertain) ++row_uncertain[size_t(y)];
      }
  });
  int saturated = 0;
  for (int y = 0; y < h; ++y) {
    r.lit_pixels += row_lit[size_t(y)];
    saturated += row_saturated[size_t(y)];
    r.uncertain_lsb_pixels += row_uncertain[size_t(y)];
  }
  if (r.lit_pixels < o.min_lit_share * w * h)
    throw Error("decode: almost no camera pixel changes between the white and the black frame (" +
                std::to_string(r.lit_pixels) + " of " + std::to_string(w * h) +
                "): is the projector on, its output on the right display, and the camera looking at the surface?");
  if (saturated > o.max_overexposed * r.lit_pixels)
    throw Error("decode: the white frame is overexposed on " + std::to_string(100 * saturated / r.lit_pixels) +
                "% of the lit pixels: lower the camera's exposure or gain");
  r.dropped_as_outliers = drop_outliers(cx, o.neighbour_radius, o.neighbour_tolerance);
  r.dropped_as_outliers += drop_outliers(cy, o.neighbour_radius, o.neighbour_tolerance);
  cv::Mat fx, fy;
  const double res_x = fit_planes(cx, o.fit_radius, fx);
  const double res_y = fit_planes(cy, o.fit_radius, fy);
  r.fit_residual_px = std::sqrt(0.5 * (res_x * res_x + res_y * res_y));
  r.projector = cv::Mat(h, w, CV_32FC2, cv::Scalar(kNan, kNan));
  r.valid = cv::Mat::zeros(h, w, CV_8U);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float a = fx.at<float>(y, x), b = fy.at<float>(y, x);
      if (std::isnan(a) || std::isnan(b) || std::isnan(cx.at<float>(y, x)) || std::isnan(cy.at<float>(y, x))) continue;
      r.projector.at<cv::Vec2f>(y, x) = cv::Vec2f(a, b);
      r.valid.at<uint8_t>(y, x) = 255;
      ++r.valid_pixels;
    }
  return r;
}

}  // namespace likeness::calib
