#pragma once
// dlib's 68-point shape predictor (an ensemble of regression trees, Kazemi & Sullivan 2014), read
// from dlib's model file, predicting sub-pixel points.
//
// dlib's own shape_predictor::operator() rounds every point to whole pixels; at GRID's scale
// (inter-ocular distance about 45 px) one pixel is 0.022 IOD, more than the tracker's jitter, and
// lip gaps are a few pixels. So the model's parts are deserialised here in dlib's order (format
// version 1: initial shape, forests, anchor indices, deltas) and the same cascade is run with
// dlib's helpers, keeping the floating-point result. Rounded, it equals dlib's output (tested).
//
// A loaded ShapeModel is immutable and may be used from any number of threads at once.
#include <filesystem>
#include <memory>

namespace likeness::capture {

// Installed by Debian's libdlib-data (iBUG 300-W layout). Licence caveat: Debian marks it CC0,
// but upstream notes that the iBUG 300-W training data excludes commercial use.
inline constexpr char kDefaultShapeModelPath[] =
    "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

class ShapeModel {
 public:
  // Throws likeness::Error naming the path when the file is missing, is not a dlib shape
  // predictor, or does not predict 68 points. Takes about a second (99.7 MB).
  static std::shared_ptr<const ShapeModel> load(
      const std::filesystem::path& path = kDefaultShapeModelPath);

  struct Impl;  // dlib types; see shape_model_impl.h
  explicit ShapeModel(std::unique_ptr<Impl> impl);
  ~ShapeModel();
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace likeness::capture
