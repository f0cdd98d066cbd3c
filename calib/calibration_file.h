#pragma once
// The calibration file (JSON, versioned, written atomically): the projector's model (intrinsics,
// lens distortion k1 k2 p1 p2 k3, pose in the block frame), the glass, the surface's hash, the output
// resolution, the correspondences (so a solve can be redone) and the solve's figures.
// Loading checks every field and throws likeness::Error naming the file and the field;
// check_matches() refuses a calibration made for another surface or resolution.
#include <filesystem>
#include <string>
#include <vector>

#include "calib/correspondences.h"
#include "calib/refraction.h"

namespace likeness::calib {

inline constexpr int kCalibrationFileVersion = 1;

struct CalibrationStats {
  std::string method;             // "automatic", "manual" or "simulated"
  double reproj_rms_px = 0;
  int correspondences = 0;
  int inliers = 0;
  double decode_valid_share = 0;  // automatic path only
  std::string quality;            // "good" or "low"
  std::vector<std::string> quality_reasons;
};

struct Calibration {
  std::string projector_name;  // the projector model, free text
  Device projector;
  GlassFront glass;
  GlassModel model = GlassModel::Apparent;
  std::string surface_hash;
  std::string surface_source;
  Vec3 block_size = Vec3::Zero();
  std::vector<Correspondence> correspondences;
  CalibrationStats stats;

  int output_width() const { return projector.intrinsics.width; }
  int output_height() const { return projector.intrinsics.height; }
};

void save_calibration(const Calibration& calibration, const std::filesystem::path& path);
Calibration load_calibration(const std::filesystem::path& path);
Calibration parse_calibration(const std::string& text, const std::string& source);
std::string format_calibration(const Calibration& calibration);

// Throws likeness::Error with the reason when `calibration` is not for this surface and output.
void check_matches(const Calibration& calibration, const std::string& surface_hash, int output_width,
                   int output_height, const std::string& source);

const char* glass_model_name(GlassModel model);
GlassModel parse_glass_model(const std::string& name);  // throws for an unknown name

}  // namespace likeness::calib
