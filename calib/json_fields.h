#pragma once
// Reading the calib files (calibration.json, projector intrinsics): field access that names the
// file and the field in every error.
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "avatar/common/error.h"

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


}  // namespace likeness::calib
