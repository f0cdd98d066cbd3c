#include "calib/decoder.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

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
int drop_outliers(cv::Mat& codes, int radius, double tolerance) {
  cv::Mat in = codes.clone();
  int dropped = 0;
  for (int y = 0; y < in.rows; ++y) {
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
  }
  return dropped;
}

// Least-squares plane v = a + b x + c y over the valid codes of each window, evaluated at the
// window's centre. Box filters give every window's sums at once. Returns the residual RMS.
double fit_planes(const cv::Mat& codes, int radius, cv::Mat& out) {
  const int w = codes.cols, h = codes.rows;
  cv::Mat m(h, w, CV_64F), v(h, w, CV_64F), X(h, w, CV_64F), Y(h, w, CV_64F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float c = codes.at<float>(y, x);
      const bool ok = !std::isnan(c);
      m.at<double>(y, x) = ok ? 1 : 0;
      v.at<double>(y, x) = ok ? c : 0;
      X.at<double>(y, x) = x;
      Y.at<double>(y, x) = y;
    }
  const cv::Size k(2 * radius + 1, 2 * radius + 1);
  auto box = [&](const cv::Mat& a) {
    cv::Mat r;
    cv::boxFilter(a, r, CV_64F, k, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    return r;
  };
  // Coordinates relative to the window centre keep the normal equations well scaled:
  // sums of dx = X - x are sum(m X) - x sum(m), and so on.
  const cv::Mat mX = m.mul(X), mY = m.mul(Y);
  const cv::Mat s1 = box(m), sx = box(mX), sy = box(mY), sxx = box(mX.mul(X)), sxy = box(mX.mul(Y)),
                syy = box(mY.mul(Y)), sv = box(v), svx = box(v.mul(X)), svy = box(v.mul(Y)), svv = box(v.mul(v));
  out = cv::Mat(h, w, CV_32F, cv::Scalar(kNan));
  const double min_count = 0.5 * k.area();
  double sum_sq = 0, count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (std::isnan(codes.at<float>(y, x))) continue;
      const double n = s1.at<double>(y, x);
      if (n < min_count) continue;
      // Centred sums.
      const double Sx = sx.at<double>(y, x) - x * n, Sy = sy.at<double>(y, x) - y * n;
      const double Sxx = sxx.at<double>(y, x) - 2 * x * sx.at<double>(y, x) + x * x * n;
      const double Syy = syy.at<double>(y, x) - 2 * y * sy.at<double>(y, x) + y * y * n;
      const double Sxy = sxy.at<double>(y, x) - x * sy.at<double>(y, x) - y * sx.at<double>(y, x) + x * y * n;
      const double Sv = sv.at<double>(y, x);
      const double Svx = svx.at<double>(y, x) - x * Sv, Svy = svy.at<double>(y, x) - y * Sv;
      cv::Matx33d A(n, Sx, Sy, Sx, Sxx, Sxy, Sy, Sxy, Syy);
      cv::Vec3d rhs(Sv, Svx, Svy);
      cv::Vec3d abc;
      if (!cv::solve(A, rhs, abc, cv::DECOMP_CHOLESKY)) continue;
      out.at<float>(y, x) = float(abc[0]);
      // Residual sum of squares of the window: sum v^2 - abc . rhs.
      const double rss = svv.at<double>(y, x) - (abc[0] * Sv + abc[1] * Svx + abc[2] * Svy);
      if (rss > 0 && n > 3) { sum_sq += rss / (n - 3); count += 1; }
    }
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
  int saturated = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double contrast = double(white.at<uint8_t>(y, x)) - double(black.at<uint8_t>(y, x));
      if (contrast < o.min_contrast) continue;
      r.lit.at<uint8_t>(y, x) = 255;
      ++r.lit_pixels;
      if (white.at<uint8_t>(y, x) >= 254) ++saturated;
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
      if (uncertain) ++r.uncertain_lsb_pixels;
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
