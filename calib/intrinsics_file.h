#pragma once
// The projector intrinsics file: one per projector model, made once on a bench with a
// checkerboard (calib/projector_intrinsics.h) and reused by every calibration of that model
// (`--intrinsics FILE` of calib simulate / calib manual). JSON, versioned, written atomically;
// loading checks every field and names the file and the field at fault.
#include <filesystem>
#include <string>

#include "calib/projector_intrinsics.h"

namespace likeness::calib {

inline constexpr int kIntrinsicsFileVersion = 1;

struct IntrinsicsFile {
  std::string projector_name;   // the projector model, free text
  std::string method;           // "gray-code checkerboard" or "simulated"
  ProjectorIntrinsics fit;
  Checkerboard board;
};

void save_intrinsics_file(const IntrinsicsFile& file, const std::filesystem::path& path);
IntrinsicsFile load_intrinsics_file(const std::filesystem::path& path);
IntrinsicsFile parse_intrinsics_file(const std::string& text, const std::string& source);
std::string format_intrinsics_file(const IntrinsicsFile& file);

// True when `text` is a projector intrinsics file (its "format" field), so a command's
// --intrinsics can take either this file or a calibration.json.
bool is_intrinsics_file(const std::string& text);

// The pinhole the face solve uses. Throws likeness::Error when the file is for another output
// resolution, or when its distortion moves any border pixel by more than `max_distortion_px`
// (the face pipeline models no distortion: such a projector needs its keystone/zoom reset or a
// pipeline that undistorts).
Intrinsics intrinsics_for_solve(const IntrinsicsFile& file, int width, int height, const std::string& source,
                                double max_distortion_px = 0.25);

}  // namespace likeness::calib
