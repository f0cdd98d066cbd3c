#include "avatar/photo/build_avatar.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "avatar/photo/face_detection.h"
#include "avatar/photo/face_fit.h"
#include "avatar/photo/eyes.h"
#include "avatar/photo/image_extension.h"
#include "avatar/photo/mouth_interior.h"

namespace likeness::photo {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Eigen::MatrixXd field_of(const motion::Basis& basis, uint32_t f) {
  Eigen::MatrixXd out(basis.vertex_count, 3);
  for (uint32_t v = 0; v < basis.vertex_count; ++v)
    for (int k = 0; k < 3; ++k) out(v, k) = double(basis.fields_xyz[(size_t(f) * basis.vertex_count + v) * 3 + size_t(k)]);
  return out;
}

motion::Basis basis_from_fields(const motion::Basis& like, const std::vector<Eigen::MatrixXd>& fields) {
  motion::Basis out;
  out.vertex_count = uint32_t(fields.front().rows());
  out.mode_count = like.mode_count;
  out.blend_shape_count = like.blend_shape_count;
  out.names = like.names;
  out.fields_xyz.resize(size_t(out.vertex_count) * 3 * fields.size());
  for (size_t f = 0; f < fields.size(); ++f)
    for (Eigen::Index v = 0; v < fields[f].rows(); ++v)
      for (int k = 0; k < 3; ++k)
        out.fields_xyz[(f * out.vertex_count + size_t(v)) * 3 + size_t(k)] = float(fields[f](v, k));
  return out;
}

}  // namespace

RgbaImage photo_texture(const Photo& photo) {
  cv::Mat rgba;
  cv::cvtColor(photo.bgr, rgba, cv::COLOR_BGR2RGBA);
  RgbaImage image;
  image.width = uint32_t(rgba.cols);
  image.height = uint32_t(rgba.rows);
  image.pixels.assign(rgba.datastart, rgba.dataend);
  return image;
}

FeaturePoints detect_feature_points(const Photo& photo, const capture::ShapeModel& model,
                                    const std::string& source_name, BuildReport& report) {
  const DetectedFace face = detect_face(photo.bgr, model, source_name);
  report.warnings.insert(report.warnings.end(), face.warnings.begin(), face.warnings.end());
  FeaturePoints points = features_from_ibug68(face.ibug, uint32_t(photo.bgr.cols), uint32_t(photo.bgr.rows));
  // The predictor may put a jaw point a little outside a tightly cropped photo: clamp it to the
  // border (the warp only needs a plausible point there), and say so.
  int clamped = 0;
  for (int i = 0; i < kFeatureCount; ++i) {
    const double x = std::clamp(points.xy(i, 0), 0.0, double(points.image_width));
    const double y = std::clamp(points.xy(i, 1), 0.0, double(points.image_height));
    clamped += (x != points.xy(i, 0) || y != points.xy(i, 1)) ? 1 : 0;
    points.xy.row(i) << x, y;
  }
  if (clamped > 0)
    report.warnings.push_back(std::to_string(clamped) + " detected point(s) lay outside the photo and were moved to its edge");
  return points;
}

Avatar build_avatar(const Photo& photo, const FeaturePoints& points, const mesh::Mesh& prototype,
                    const motion::Basis& prototype_basis, const BuildSettings& settings, BuildReport& report) {
  const auto start = std::chrono::steady_clock::now();
  if (points.image_width != uint32_t(photo.bgr.cols) || points.image_height != uint32_t(photo.bgr.rows))
    throw Error("the feature points are for a " + std::to_string(points.image_width) + "x" +
                std::to_string(points.image_height) + " image but the photo is " + std::to_string(photo.bgr.cols) + "x" +
                std::to_string(photo.bgr.rows));
  validate_feature_points(points, "feature points");
  if (prototype_basis.vertex_count != prototype.vertex_count())
    throw Error("the motion basis has " + std::to_string(prototype_basis.vertex_count) +
                " vertices but the prototype has " + std::to_string(prototype.vertex_count()));

  const PrototypeWarp warp(prototype, points);
  FittedFace fitted = fit_prototype(prototype, warp);
  Avatar avatar;
  avatar.frame = warp.frame();
  avatar.face_vertex_count = uint32_t(fitted.mesh.vertex_count());
  const ImageExtension extension = extend_over_image(fitted.mesh, avatar.frame, settings.extension_falloff);
  std::vector<Eigen::MatrixXd> fields;
  for (uint32_t f = 0; f < prototype_basis.field_count(); ++f)
    fields.push_back(extend_field(transfer_field(field_of(prototype_basis, f), fitted.jacobians), extension));
  avatar.basis = basis_from_fields(prototype_basis, fields);
  avatar.mesh = std::move(fitted.mesh);
  avatar.texture = photo_texture(photo);
  avatar.points = points;
  report.seconds_fit = seconds_since(start);
  if (settings.eyes) {
    const auto eyes_start = std::chrono::steady_clock::now();
    avatar.eyes = build_eyeballs(photo.bgr, avatar.mesh, avatar.frame, settings.seed, report.warnings);
    report.seconds_eyes = seconds_since(eyes_start);
  }
  if (settings.mouth) {
    const auto mouth_start = std::chrono::steady_clock::now();
    avatar.mouth = build_mouth_interior(avatar.mesh, avatar.basis);
    report.seconds_mouth = seconds_since(mouth_start);
  }
  validate_avatar(avatar, "the built avatar");
  return avatar;
}

}  // namespace likeness::photo
