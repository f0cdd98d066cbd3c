#pragma once
// The paper's 38 feature points (section 5.1, figure 2): the correspondences between the
// prototype face and a photograph from which the prototype is warped onto the face. The paper
// does not list its 38; this is the project's documented set (docs/avatar.md draws it), chosen
// so that every one is a point a person can place by eye and dlib's 68 iBUG points give it:
//   jaw 9        iBUG 0 2 4 6 8 10 12 14 16 (ear to ear through the chin)
//   brows 6      17 19 21 | 22 24 26 (outer, middle, inner of each brow)
//   eyes 8       per eye: outer corner, inner corner, upper-lid middle (mean of iBUG 37/38 or
//                43/44), lower-lid middle (mean of 40/41 or 46/47)
//   nose 5       27 (bridge top), 30 (tip), 31, 33, 35 (the base: wings and middle)
//   mouth 10     outer 48 50 51 52 54 56 57 58, inner 62 (upper) 66 (lower)
// Each maps to one vertex of the prototype (MediaPipe's 468-vertex canonical face). Image
// coordinates are pixels, x right, y down, of the photograph as displayed (EXIF orientation
// applied).
//
// Points file (JSON, `likeness-points` version 1), written by `likeness build` next to the
// avatar and accepted back by `likeness build --points` so a user can correct a detection:
//   {"format": "likeness-points", "version": 1, "image": {"width": W, "height": H},
//    "source": "dlib-68" | "manual", "points": {"jaw_0": [x, y], ..., "mouth_inner_lower": [x, y]}}
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace likeness::photo {

constexpr int kFeatureCount = 38;

struct FeatureDefinition {
  const char* name;
  uint32_t prototype_vertex;    // MediaPipe canonical-face vertex index
  std::array<int, 2> ibug;      // the iBUG-68 points averaged to get it (equal when one point)
};

const std::array<FeatureDefinition, kFeatureCount>& feature_definitions();

// Index of a feature by name, or -1.
int feature_index(const std::string& name);

struct FeaturePoints {
  uint32_t image_width = 0, image_height = 0;
  std::string source;               // "dlib-68" (detected) or "manual" (a points file)
  Eigen::Matrix<double, kFeatureCount, 2> xy;  // pixels
};

// The 38 points from dlib's 68 (x, y per row, pixels).
FeaturePoints features_from_ibug68(const Eigen::Matrix<double, 68, 2>& ibug, uint32_t width, uint32_t height);

// Throws likeness::Error (prefixed by `source_name`) when a point is not finite or lies
// outside the image.
void validate_feature_points(const FeaturePoints& points, const std::string& source_name);

std::string format_points_json(const FeaturePoints& points);
// Parses and validates: the format word and version, the image size, all 38 names present,
// no unknown names, every point [x, y] finite and inside the image (the caller checks the
// image size against its photo).
FeaturePoints parse_points_json(const std::string& text, const std::string& source_name);
FeaturePoints load_points_json(const std::filesystem::path& path);
void save_points_json(const FeaturePoints& points, const std::filesystem::path& path);  // atomic

}  // namespace likeness::photo
