#pragma once
// Reading the calib files (calibration.json, projector intrinsics): the JSON document with its
// format and version checked, field access that names the file and the field in every error,
// and the pinhole block both files share.
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "avatar/common/error.h"
#include "calib/geometry.h"

namespace likeness::calib {

// Field access that names the file and the field in every error (paths like "projector.fx").
struct FieldReader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(source + ": field '" + field + "' " + what);
  }
  const nlohmann::json& at(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + key, "is missing");
    return j.at(key);
  }
  double number(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const nlohmann::json& v = at(j, key, path);
    if (!v.is_number()) fail(path + key, "is not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path + key, "is not finite");
    return d;
  }
  int integer(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const nlohmann::json& v = at(j, key, path);
    if (!v.is_number_integer()) fail(path + key, "is not an integer");
    return v.get<int>();
  }
  std::string text(const nlohmann::json& j, const std::string& key, const std::string& path) const {
    const nlohmann::json& v = at(j, key, path);
    if (!v.is_string()) fail(path + key, "is not a string");
    return v.get<std::string>();
  }
  Eigen::VectorXd vector(const nlohmann::json& v, int n, const std::string& field) const {
    if (!v.is_array() || int(v.size()) != n) fail(field, "is not an array of " + std::to_string(n) + " numbers");
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      if (!v[size_t(i)].is_number() || !std::isfinite(v[size_t(i)].get<double>()))
        fail(field, "has an entry that is not a finite number");
      out[i] = v[size_t(i)].get<double>();
    }
    return out;
  }
};

// Parses `text` as a calib file of `format` (e.g. "likeness-calibration") at `version`; `kind`
// names it in errors ("calibration", "projector intrinsics"): not JSON, another format, another
// version.
inline nlohmann::json parse_calib_json(const std::string& text, const std::string& source, const std::string& format,
                                       const std::string& kind, int version) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(source + ": not a " + kind + " file (JSON error at byte " + std::to_string(e.byte) + ")");
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != format)
    throw Error(source + ": not a likeness " + kind + " file (no \"format\": \"" + format + "\")");
  const int found = FieldReader{source}.integer(j, "version", "");
  if (found != version)
    throw Error(source + ": " + kind + " file version " + std::to_string(found) + " is not supported (this build reads " +
                std::to_string(version) + ")");
  return j;
}

// The "projector" object's width, height, fx, fy, cx, cy: a resolution of min_side..16384 and
// positive focal lengths.
inline Intrinsics read_pinhole(const FieldReader& rd, const nlohmann::json& p, int min_side) {
  Intrinsics in;
  in.width = rd.integer(p, "width", "projector.");
  in.height = rd.integer(p, "height", "projector.");
  if (in.width < min_side || in.height < min_side || in.width > 16384 || in.height > 16384)
    rd.fail("projector.width/height", "is not a usable resolution");
  in.fx = rd.number(p, "fx", "projector.");
  in.fy = rd.number(p, "fy", "projector.");
  in.cx = rd.number(p, "cx", "projector.");
  in.cy = rd.number(p, "cy", "projector.");
  if (in.fx <= 0 || in.fy <= 0) rd.fail("projector.fx/fy", "must be positive");
  return in;
}

// The "projector" object's "distortion" [k1 k2 p1 p2 k3] into `in`, refused (naming the field)
// when it is not finite or its mapping folds over the image (check_distortion).
inline void read_distortion(const FieldReader& rd, const nlohmann::json& p, Intrinsics& in) {
  const auto d = rd.vector(rd.at(p, "distortion", "projector."), 5, "projector.distortion");
  for (int i = 0; i < 5; ++i) in.distortion[size_t(i)] = d[i];
  if (const std::string why = check_distortion(in); !why.empty()) rd.fail("projector.distortion", "is refused: " + why);
}

}  // namespace likeness::calib
