// Iris by Hough transform and Efros-Leung texture synthesis, from synthetic images.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "avatar/photo/iris_hough.h"
#include "avatar/photo/texture_synthesis.h"

namespace likeness::photo {
namespace {

// A synthetic eye: sclera, a dark iris (with a darker pupil) at a sub-pixel centre, the top and
// bottom of the iris hidden by skin-coloured lids, noise. Drawn 8x supersampled.
cv::Mat synthetic_eye(double cx, double cy, double r, unsigned seed) {
  const int w = 90, h = 50, ss = 8;
  cv::Mat big(h * ss, w * ss, CV_8UC1, cv::Scalar(205));
  const auto at = [&](double v) { return int(std::lround(v * ss)); };
  cv::circle(big, cv::Point(at(cx), at(cy)), at(r), cv::Scalar(70), cv::FILLED, cv::LINE_AA);
  cv::circle(big, cv::Point(at(cx), at(cy)), at(0.4 * r), cv::Scalar(25), cv::FILLED, cv::LINE_AA);
  cv::rectangle(big, cv::Rect(0, 0, w * ss, at(cy - 0.75 * r)), cv::Scalar(150), cv::FILLED);
  cv::rectangle(big, cv::Rect(0, at(cy + 0.8 * r), w * ss, h * ss), cv::Scalar(150), cv::FILLED);
  cv::Mat eye;
  cv::resize(big, eye, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat noise(eye.size(), CV_16SC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6);
  cv::Mat out;
  eye.convertTo(out, CV_16SC1);
  out += noise;
  out.convertTo(out, CV_8UC1);
  return out;
}

TEST(IrisHough, FindsASyntheticIrisWithinOnePixel) {
  const double cases[][3] = {{40.3, 24.6, 11.2}, {52.7, 26.1, 9.6}, {33.5, 23.2, 13.4}};
  unsigned seed = 1;
  for (const auto& c : cases) {
    const cv::Mat eye = synthetic_eye(c[0], c[1], c[2], seed++);
    const Circle found = find_iris(eye, 6.0, 18.0);
    EXPECT_LT(std::hypot(found.x - c[0], found.y - c[1]), 1.0) << "centre " << found.x << "," << found.y;
    EXPECT_LT(std::abs(found.radius - c[2]), 1.0) << "radius " << found.radius;
  }
  // Negative control: pure noise has no circle scoring like an iris.
  cv::Mat noise(50, 90, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::UNIFORM, 100, 160);
  const Circle real = find_iris(synthetic_eye(40.3, 24.6, 11.2, 9), 6.0, 18.0);
  EXPECT_LT(find_iris(noise, 6.0, 18.0).score, 0.5 * real.score);
}

// A colour texture with structure: diagonal stripes of period 6 with random hues per stripe
// row, plus noise.
cv::Mat striped_texture(int size, unsigned seed) {
  cv::Mat t(size, size, CV_8UC3);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 8.0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool dark = ((x + y) / 3) % 2 == 0;
      const double base = dark ? 60 : 180;
      t.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uint8_t>(base + n(rng)),
                                        cv::saturate_cast<uint8_t>(0.8 * base + n(rng)),
                                        cv::saturate_cast<uint8_t>(0.5 * base + 40 + n(rng)));
    }
  return t;
}

// Share of horizontally adjacent pixel pairs whose brightness differs by > 60: the stripes
// make about a third of them edges; a flat or blurred fill has none.
double edge_share(const cv::Mat& t, const cv::Mat& mask) {
  int edges = 0, pairs = 0;
  for (int y = 0; y < t.rows; ++y)
    for (int x = 0; x + 1 < t.cols; ++x) {
      if (!mask.at<uint8_t>(y, x) || !mask.at<uint8_t>(y, x + 1)) continue;
      ++pairs;
      edges += std::abs(int(t.at<cv::Vec3b>(y, x)[0]) - int(t.at<cv::Vec3b>(y, x + 1)[0])) > 60;
    }
  return pairs ? double(edges) / pairs : 0;
}

TEST(TextureSynthesis, FillsAHoleWithTheSourceStatistics) {
  const int size = 48;
  const cv::Mat original = striped_texture(size, 4);
  cv::Mat hole = cv::Mat::zeros(size, size, CV_8UC1);
  cv::circle(hole, cv::Point(24, 24), 11, cv::Scalar(255), cv::FILLED);
  const cv::Mat known = ~hole;
  cv::Mat image = original.clone();
  image.setTo(cv::Scalar(0, 255, 0), hole);  // what is there must not leak into the result
  synthesize_texture(image, known, hole, known, SynthesisSettings{7, 0.1, 11});
  cv::Scalar mean_src, std_src, mean_fill, std_fill;
  cv::meanStdDev(original, mean_src, std_src, known);
  cv::meanStdDev(image, mean_fill, std_fill, hole);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(mean_fill[k], mean_src[k], 0.1 * mean_src[k]) << "channel " << k;
    EXPECT_NEAR(std_fill[k], std_src[k], 0.15 * std_src[k]) << "channel " << k;
  }
  const double source_edges = edge_share(original, known), fill_edges = edge_share(image, hole);
  EXPECT_NEAR(fill_edges, source_edges, 0.25 * source_edges) << "the stripes' structure continues";
  // Negative control: a mean-colour fill matches the mean but not the spread or the structure.
  cv::Mat flat = original.clone();
  flat.setTo(mean_src, hole);
  cv::Scalar mean_flat, std_flat;
  cv::meanStdDev(flat, mean_flat, std_flat, hole);
  EXPECT_GT(std::abs(std_flat[0] - std_src[0]), 0.15 * std_src[0]);
  EXPECT_LT(edge_share(flat, hole), 0.25 * source_edges);
  // Deterministic for a seed.
  cv::Mat again = original.clone();
  synthesize_texture(again, known, hole, known, SynthesisSettings{7, 0.1, 11});
  EXPECT_EQ(cv::norm(again, image, cv::NORM_INF), 0.0);
}

TEST(TextureSynthesis, RefusesWhenNothingIsKnown) {
  cv::Mat image(20, 20, CV_8UC3, cv::Scalar(0));
  const cv::Mat all(20, 20, CV_8UC1, cv::Scalar(255)), none = cv::Mat::zeros(20, 20, CV_8UC1);
  EXPECT_THROW(synthesize_texture(image, none, all, none), Error);
}

}  // namespace
}  // namespace likeness::photo
