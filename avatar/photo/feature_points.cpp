#include "avatar/photo/feature_points.h"

#include <cmath>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/motion/landmark_map.h"

namespace likeness::photo {
namespace {

constexpr uint32_t kFromTable = ~0u;  // the vertex comes from the 68-point table

std::array<FeatureDefinition, kFeatureCount> build_definitions() {
  // Subject's right = image left; iBUG numbering as dlib's predictor.
  std::array<FeatureDefinition, kFeatureCount> d = {{
      {"jaw_0", kFromTable, {0, 0}},   {"jaw_2", kFromTable, {2, 2}},   {"jaw_4", kFromTable, {4, 4}},
      {"jaw_6", kFromTable, {6, 6}},   {"chin", kFromTable, {8, 8}},    {"jaw_10", kFromTable, {10, 10}},
      {"jaw_12", kFromTable, {12, 12}}, {"jaw_14", kFromTable, {14, 14}}, {"jaw_16", kFromTable, {16, 16}},
      {"right_brow_outer", kFromTable, {17, 17}}, {"right_brow_middle", kFromTable, {19, 19}},
      {"right_brow_inner", kFromTable, {21, 21}}, {"left_brow_inner", kFromTable, {22, 22}},
      {"left_brow_middle", kFromTable, {24, 24}}, {"left_brow_outer", kFromTable, {26, 26}},
      {"right_eye_outer", kFromTable, {36, 36}}, {"right_eye_inner", kFromTable, {39, 39}},
      // The lid middles are not iBUG points: the mean of the two lid points either side, which
      // lands on the prototype's lid-contour middle vertex.
      {"right_eye_upper", 159, {37, 38}}, {"right_eye_lower", 145, {40, 41}},
      {"left_eye_inner", kFromTable, {42, 42}}, {"left_eye_outer", kFromTable, {45, 45}},
      {"left_eye_upper", 386, {43, 44}}, {"left_eye_lower", 374, {46, 47}},
      {"nose_bridge", kFromTable, {27, 27}}, {"nose_tip", kFromTable, {30, 30}},
      {"nose_right_wing", kFromTable, {31, 31}}, {"nose_base", kFromTable, {33, 33}},
      {"nose_left_wing", kFromTable, {35, 35}},
      {"mouth_right_corner", kFromTable, {48, 48}}, {"upper_lip_right", kFromTable, {50, 50}},
      {"upper_lip_middle", kFromTable, {51, 51}}, {"upper_lip_left", kFromTable, {52, 52}},
      {"mouth_left_corner", kFromTable, {54, 54}}, {"lower_lip_left", kFromTable, {56, 56}},
      {"lower_lip_middle", kFromTable, {57, 57}}, {"lower_lip_right", kFromTable, {58, 58}},
      {"mouth_inner_upper", kFromTable, {62, 62}}, {"mouth_inner_lower", kFromTable, {66, 66}},
  }};
  for (auto& f : d)
    if (f.prototype_vertex == kFromTable) f.prototype_vertex = motion::ibug68_to_prototype()[size_t(f.ibug[0])];
  return d;
}

}  // namespace

const std::array<FeatureDefinition, kFeatureCount>& feature_definitions() {
  static const auto definitions = build_definitions();
  return definitions;
}

int feature_index(const std::string& name) {
  const auto& d = feature_definitions();
  for (int i = 0; i < kFeatureCount; ++i)
    if (name == d[size_t(i)].name) return i;
  return -1;
}

FeaturePoints features_from_ibug68(const Eigen::Matrix<double, 68, 2>& ibug, uint32_t width, uint32_t height) {
  FeaturePoints out;
  out.image_width = width;
  out.image_height = height;
  out.source = "dlib-68";
  const auto& d = feature_definitions();
  for (int i = 0; i < kFeatureCount; ++i)
    out.xy.row(i) = 0.5 * (ibug.row(d[size_t(i)].ibug[0]) + ibug.row(d[size_t(i)].ibug[1]));
  return out;
}

void validate_feature_points(const FeaturePoints& points, const std::string& source_name) {
  if (points.image_width == 0 || points.image_height == 0)
    throw Error(source_name + ": the image size is missing or zero");
  for (int i = 0; i < kFeatureCount; ++i) {
    const double x = points.xy(i, 0), y = points.xy(i, 1);
    const std::string name = feature_definitions()[size_t(i)].name;
    if (!std::isfinite(x) || !std::isfinite(y)) throw Error(source_name + ": point '" + name + "' is not finite");
    if (x < 0.0 || y < 0.0 || x > double(points.image_width) || y > double(points.image_height))
      throw Error(source_name + ": point '" + name + "' (" + std::to_string(x) + ", " + std::to_string(y) +
                  ") lies outside the " + std::to_string(points.image_width) + "x" +
                  std::to_string(points.image_height) + " image");
  }
}

std::string format_points_json(const FeaturePoints& points) {
  // Written by hand (one point per line) so the file is easy to edit; parsed with nlohmann.
  std::string out = "{\n  \"format\": \"likeness-points\",\n  \"version\": 1,\n";
  out += "  \"image\": {\"width\": " + std::to_string(points.image_width) +
         ", \"height\": " + std::to_string(points.image_height) + "},\n";
  out += "  \"source\": " + nlohmann::json(points.source).dump() + ",\n  \"points\": {\n";
  char buffer[160];
  for (int i = 0; i < kFeatureCount; ++i) {
    std::snprintf(buffer, sizeof buffer, "    \"%s\": [%.3f, %.3f]%s\n", feature_definitions()[size_t(i)].name,
                  points.xy(i, 0), points.xy(i, 1), i + 1 < kFeatureCount ? "," : "");
    out += buffer;
  }
  return out + "  }\n}\n";
}

FeaturePoints parse_points_json(const std::string& text, const std::string& source_name) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(source_name + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", "") != "likeness-points")
    throw Error(source_name + ": not a points file (\"format\": \"likeness-points\" missing)");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    throw Error(source_name + ": unsupported points-file version (this program reads version 1)");
  FeaturePoints out;
  const auto& image = j.contains("image") ? j["image"] : nlohmann::json();
  if (!image.is_object() || !image.contains("width") || !image.contains("height") ||
      !image["width"].is_number_unsigned() || !image["height"].is_number_unsigned())
    throw Error(source_name + ": \"image\": {\"width\", \"height\"} missing or not positive integers");
  out.image_width = image["width"].get<uint32_t>();
  out.image_height = image["height"].get<uint32_t>();
  out.source = j.contains("source") && j["source"].is_string() ? j["source"].get<std::string>() : "manual";
  if (!j.contains("points") || !j["points"].is_object()) throw Error(source_name + ": \"points\" object missing");
  std::set<int> seen;
  for (const auto& [name, value] : j["points"].items()) {
    const int index = feature_index(name);
    if (index < 0) throw Error(source_name + ": unknown point '" + name + "' (docs/avatar.md lists the 38 names)");
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
      throw Error(source_name + ": point '" + name + "' must be [x, y] in pixels");
    out.xy(index, 0) = value[0].get<double>();
    out.xy(index, 1) = value[1].get<double>();
    seen.insert(index);
  }
  if (int(seen.size()) != kFeatureCount) {
    std::string missing;
    for (int i = 0; i < kFeatureCount; ++i)
      if (!seen.count(i)) missing += (missing.empty() ? "" : ", ") + std::string(feature_definitions()[size_t(i)].name);
    throw Error(source_name + ": " + std::to_string(kFeatureCount - int(seen.size())) + " of the 38 points missing: " +
                missing);
  }
  validate_feature_points(out, source_name);
  return out;
}

FeaturePoints load_points_json(const std::filesystem::path& path) {
  return parse_points_json(read_file(path), path.string());
}

void save_points_json(const FeaturePoints& points, const std::filesystem::path& path) {
  const std::string text = format_points_json(points);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace likeness::photo
