#include "calib/calibration_file.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "calib/json_fields.h"

namespace likeness::calib {
namespace {

using nlohmann::json;

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace

const char* glass_model_name(GlassModel model) {
  switch (model) {
    case GlassModel::Apparent: return "apparent";
    case GlassModel::Exact: return "exact";
    case GlassModel::Ignore: break;
  }
  return "ignore";
}

GlassModel parse_glass_model(const std::string& name) {
  if (name == "apparent") return GlassModel::Apparent;
  if (name == "exact") return GlassModel::Exact;
  if (name == "ignore") return GlassModel::Ignore;
  throw Error("unknown glass model '" + name + "' (apparent, exact, ignore)");
}

std::string format_calibration(const Calibration& c) {
  json j;
  j["format"] = "likeness-calibration";
  j["version"] = kCalibrationFileVersion;
  const auto& in = c.projector.intrinsics;
  Eigen::Matrix<double, 9, 1> r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[3 * i + k] = c.projector.pose.rotation(i, k);
  j["projector"] = {{"name", c.projector_name},
                    {"width", in.width}, {"height", in.height},
                    {"fx", in.fx}, {"fy", in.fy}, {"cx", in.cx}, {"cy", in.cy},
                    {"distortion", json::array({in.distortion[0], in.distortion[1], in.distortion[2], in.distortion[3],
                                                in.distortion[4]})},
                    {"rotation", vec(r)}, {"translation", vec(c.projector.pose.translation)}};
  j["glass"] = {{"front_point", vec(c.glass.point)}, {"front_normal", vec(c.glass.normal)},
                {"index", c.glass.index}, {"model", glass_model_name(c.model)}};
  j["surface"] = {{"hash", c.surface_hash}, {"source", c.surface_source}, {"block_size_mm", vec(c.block_size)}};
  json pts = json::array();
  for (const auto& p : c.correspondences)
    pts.push_back({p.camera.x(), p.camera.y(), p.projector.x(), p.projector.y(), p.surface.x(), p.surface.y(), p.surface.z()});
  j["correspondences"] = pts;
  const auto& s = c.stats;
  j["stats"] = {{"method", s.method}, {"reproj_rms_px", s.reproj_rms_px}, {"correspondences", s.correspondences},
                {"inliers", s.inliers}, {"decode_valid_share", s.decode_valid_share}, {"quality", s.quality},
                {"quality_reasons", s.quality_reasons}};
  return j.dump(1) + "\n";
}

void save_calibration(const Calibration& c, const std::filesystem::path& path) {
  const std::string text = format_calibration(c);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

Calibration parse_calibration(const std::string& text, const std::string& source) {
  const json j = parse_calib_json(text, source, "likeness-calibration", "calibration", kCalibrationFileVersion);
  const FieldReader rd{source};
  Calibration c;
  const json& p = rd.at(j, "projector", "");
  c.projector_name = rd.text(p, "name", "projector.");
  auto& in = c.projector.intrinsics;
  in = read_pinhole(rd, p, 2);
  // Version 1 always held this field (all zeros before distortion was modelled), so older files
  // load unchanged; an older build refuses a file with a non-zero entry rather than misreading it.
  read_distortion(rd, p, in);
  const auto r = rd.vector(rd.at(p, "rotation", "projector."), 9, "projector.rotation");
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) c.projector.pose.rotation(i, k) = r[3 * i + k];
  const Mat3& R = c.projector.pose.rotation;
  if ((R * R.transpose() - Mat3::Identity()).norm() > 1e-6 || std::abs(R.determinant() - 1) > 1e-6)
    rd.fail("projector.rotation", "is not a rotation matrix");
  c.projector.pose.translation = rd.vector(rd.at(p, "translation", "projector."), 3, "projector.translation");

  const json& g = rd.at(j, "glass", "");
  c.glass.point = rd.vector(rd.at(g, "front_point", "glass."), 3, "glass.front_point");
  c.glass.normal = rd.vector(rd.at(g, "front_normal", "glass."), 3, "glass.front_normal");
  if (std::abs(c.glass.normal.norm() - 1) > 1e-6) rd.fail("glass.front_normal", "is not a unit vector");
  c.glass.index = rd.number(g, "index", "glass.");
  if (c.glass.index < 1.0 || c.glass.index > 3.0) rd.fail("glass.index", "is not a refractive index (1 to 3)");
  try {
    c.model = parse_glass_model(rd.text(g, "model", "glass."));
  } catch (const Error& e) {
    rd.fail("glass.model", e.what());
  }
  const json& s = rd.at(j, "surface", "");
  c.surface_hash = rd.text(s, "hash", "surface.");
  if (c.surface_hash.size() != 16) rd.fail("surface.hash", "is not 16 hex digits");
  c.surface_source = rd.text(s, "source", "surface.");
  c.block_size = rd.vector(rd.at(s, "block_size_mm", "surface."), 3, "surface.block_size_mm");

  const json& pts = rd.at(j, "correspondences", "");
  if (!pts.is_array()) rd.fail("correspondences", "is not an array");
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto v = rd.vector(pts[i], 7, "correspondences[" + std::to_string(i) + "]");
    c.correspondences.push_back({Vec2(v[0], v[1]), Vec2(v[2], v[3]), Vec3(v[4], v[5], v[6])});
  }
  const json& st = rd.at(j, "stats", "");
  c.stats.method = rd.text(st, "method", "stats.");
  c.stats.reproj_rms_px = rd.number(st, "reproj_rms_px", "stats.");
  c.stats.correspondences = rd.integer(st, "correspondences", "stats.");
  c.stats.inliers = rd.integer(st, "inliers", "stats.");
  c.stats.decode_valid_share = rd.number(st, "decode_valid_share", "stats.");
  c.stats.quality = rd.text(st, "quality", "stats.");
  const json& reasons = rd.at(st, "quality_reasons", "stats.");
  if (!reasons.is_array()) rd.fail("stats.quality_reasons", "is not an array");
  for (const auto& reason : reasons) {
    if (!reason.is_string()) rd.fail("stats.quality_reasons", "has an entry that is not a string");
    c.stats.quality_reasons.push_back(reason.get<std::string>());
  }
  return c;
}

Calibration load_calibration(const std::filesystem::path& path) {
  return parse_calibration(read_file(path), path.string());
}

void check_matches(const Calibration& c, const std::string& surface_hash, int output_width, int output_height,
                   const std::string& source) {
  if (c.surface_hash != surface_hash)
    throw Error(source + ": calibration is for surface " + c.surface_hash + " (" + c.surface_source +
                "), not for this surface " + surface_hash + "; calibrate again for this surface");
  if (c.output_width() != output_width || c.output_height() != output_height)
    throw Error(source + ": calibration is for a " + std::to_string(c.output_width()) + "x" +
                std::to_string(c.output_height()) + " projector output, not " + std::to_string(output_width) + "x" +
                std::to_string(output_height));
}

}  // namespace likeness::calib
