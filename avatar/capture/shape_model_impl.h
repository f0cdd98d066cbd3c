#pragma once
// Private to avatar_capture: the dlib side of ShapeModel. Include only from .cpp files that are
// built with dlib's headers.
#include <dlib/image_processing/shape_predictor.h>

#include <span>
#include <vector>

#include "avatar/capture/shape_model.h"

namespace likeness::capture {

struct ShapeModel::Impl {
  dlib::matrix<float, 0, 1> initial_shape;  // normalised to the unit box, x0 y0 x1 y1 ...
  std::vector<std::vector<dlib::impl::regression_tree>> forests;  // one forest per cascade level
  std::vector<std::vector<unsigned long>> anchor_idx;             // feature pixels per level
  std::vector<std::vector<dlib::vector<float, 2>>> deltas;

  unsigned long num_parts() const { return initial_shape.size() / 2; }

  // The cascade of dlib::shape_predictor::operator(), writing x, y per part in image pixels.
  template <typename Image>
  void predict(const Image& image, const dlib::rectangle& box, std::span<float> out_xy) const {
    dlib::matrix<float, 0, 1> shape = initial_shape;
    std::vector<float> pixels;
    unsigned long leaf = 0;
    for (size_t level = 0; level < forests.size(); ++level) {
      dlib::impl::extract_feature_pixel_values(image, box, shape, initial_shape, anchor_idx[level],
                                               deltas[level], pixels);
      for (const dlib::impl::regression_tree& tree : forests[level]) shape += tree(pixels, leaf);
    }
    const dlib::point_transform_affine to_image = dlib::impl::unnormalizing_tform(box);
    for (unsigned long i = 0; i < num_parts(); ++i) {
      const dlib::vector<double, 2> p = to_image(dlib::impl::location(shape, i));
      out_xy[2 * i] = static_cast<float>(p.x());
      out_xy[2 * i + 1] = static_cast<float>(p.y());
    }
  }
};

}  // namespace likeness::capture
