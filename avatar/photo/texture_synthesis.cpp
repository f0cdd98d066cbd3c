#include "avatar/photo/texture_synthesis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "avatar/common/error.h"

namespace likeness::photo {

void synthesize_texture(cv::Mat& image, const cv::Mat& known_in, const cv::Mat& fill, const cv::Mat& source,
                        const SynthesisSettings& settings) {
  if (image.type() != CV_8UC3 || known_in.type() != CV_8UC1 || fill.type() != CV_8UC1 || source.type() != CV_8UC1 ||
      known_in.size() != image.size() || fill.size() != image.size() || source.size() != image.size())
    throw Error("texture synthesis: image must be 8-bit RGB and the masks 8-bit, all the same size");
  if (settings.window < 3 || settings.window % 2 == 0) throw Error("texture synthesis: the window must be odd and >= 3");
  const int w = image.cols, h = image.rows, half = settings.window / 2;
  std::vector<uint8_t> known(size_t(w) * size_t(h));
  std::vector<float> rgb(size_t(w) * size_t(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      known[i] = known_in.at<uint8_t>(y, x) != 0 && fill.at<uint8_t>(y, x) == 0;
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) rgb[i * 3 + size_t(k)] = float(p[k]);
    }
  // Candidates: source pixels whose whole window is inside the image and known.
  std::vector<int> candidates;
  for (int y = half; y + half < h; ++y)
    for (int x = half; x + half < w; ++x) {
      if (!source.at<uint8_t>(y, x)) continue;
      bool whole = true;
      for (int dy = -half; dy <= half && whole; ++dy)
        for (int dx = -half; dx <= half && whole; ++dx) whole = known[size_t(y + dy) * size_t(w) + size_t(x + dx)] != 0;
      if (whole) candidates.push_back(y * w + x);
    }
  std::vector<int> unfilled;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (fill.at<uint8_t>(y, x)) unfilled.push_back(y * w + x);
  if (unfilled.empty()) return;
  if (candidates.empty()) throw Error("texture synthesis: no source window is fully known (region too small)");

  const double sigma = settings.window / 6.4;
  std::vector<float> gauss(size_t(settings.window) * size_t(settings.window));
  for (int dy = -half; dy <= half; ++dy)
    for (int dx = -half; dx <= half; ++dx)
      gauss[size_t((dy + half) * settings.window + dx + half)] = float(std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma)));
  std::mt19937 rng(settings.seed);
  std::vector<float> distance(candidates.size());
  std::vector<int> offsets, weights_index;
  std::vector<float> weights, target;

  const auto neighbours_known = [&](int p) {
    const int x = p % w, y = p / w;
    int n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx >= 0 && yy >= 0 && xx < w && yy < h) n += known[size_t(yy) * size_t(w) + size_t(xx)];
      }
    return n;
  };
  while (!unfilled.empty()) {
    // The next layer: unknown pixels touching known ones, most known neighbours first.
    std::vector<std::pair<int, int>> layer;
    for (int p : unfilled)
      if (const int n = neighbours_known(p); n > 0) layer.emplace_back(-n, p);
    if (layer.empty()) {
      // An unknown island with no known pixel near it: seed it from a random candidate.
      const int p = unfilled.front();
      const int c = candidates[std::uniform_int_distribution<size_t>(0, candidates.size() - 1)(rng)];
      for (int k = 0; k < 3; ++k) rgb[size_t(p) * 3 + size_t(k)] = rgb[size_t(c) * 3 + size_t(k)];
      known[size_t(p)] = 1;
      unfilled.erase(unfilled.begin());
      continue;
    }
    std::sort(layer.begin(), layer.end());
    for (const auto& [order, p] : layer) {
      const int x = p % w, y = p / w;
      // The known pixels of p's window (offsets relative to the centre) and their weights.
      offsets.clear();
      weights.clear();
      target.clear();
      float weight_sum = 0;
      for (int dy = -half; dy <= half; ++dy)
        for (int dx = -half; dx <= half; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h || !known[size_t(yy) * size_t(w) + size_t(xx)]) continue;
          offsets.push_back(dy * w + dx);
          const float g = gauss[size_t((dy + half) * settings.window + dx + half)];
          weights.push_back(g);
          weight_sum += g;
          const size_t at = (size_t(yy) * size_t(w) + size_t(xx)) * 3;
          target.insert(target.end(), {rgb[at], rgb[at + 1], rgb[at + 2]});
        }
      float best = std::numeric_limits<float>::max();
      for (size_t c = 0; c < candidates.size(); ++c) {
        float d = 0;
        const int centre = candidates[c];
        for (size_t k = 0; k < offsets.size() && d < best * (1.0f + float(settings.epsilon)); ++k) {
          const size_t at = size_t(centre + offsets[k]) * 3;
          const float r = rgb[at] - target[3 * k], g = rgb[at + 1] - target[3 * k + 1], b = rgb[at + 2] - target[3 * k + 2];
          d += weights[k] * (r * r + g * g + b * b);
        }
        distance[c] = d;
        best = std::min(best, d);
      }
      const float limit = best * (1.0f + float(settings.epsilon)) + 1e-6f * weight_sum;
      std::vector<int> band;
      for (size_t c = 0; c < candidates.size(); ++c)
        if (distance[c] <= limit) band.push_back(candidates[c]);
      const int chosen = band[std::uniform_int_distribution<size_t>(0, band.size() - 1)(rng)];
      for (int k = 0; k < 3; ++k) rgb[size_t(p) * 3 + size_t(k)] = rgb[size_t(chosen) * 3 + size_t(k)];
      known[size_t(p)] = 1;
    }
    std::erase_if(unfilled, [&](int p) { return known[size_t(p)] != 0; });
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!fill.at<uint8_t>(y, x)) continue;
      const size_t i = (size_t(y) * size_t(w) + size_t(x)) * 3;
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(uint8_t(rgb[i]), uint8_t(rgb[i + 1]), uint8_t(rgb[i + 2]));
    }
}

}  // namespace likeness::photo
