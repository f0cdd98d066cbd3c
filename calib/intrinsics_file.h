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

// The lens the face solve uses, distortion included. Throws likeness::Error when the file is for
// another output resolution, or when its distortion moves a border pixel by more than
// `max_distortion_share` of the image diagonal. Why 5%: a rectilinear projector lens is sold with
// 1-2% TV distortion at most (a few pixels at 640x400: the tests' barrel lens moves them by
// 7.3 px, 1% of the diagonal); 38 px at 640x400 means a fisheye, a keystone or zoom warp left on,
// or a fit to boards that never reached the corners, none of which this model should extrapolate.
// (A lens whose model folds over the image was already refused by the loader.)
Intrinsics intrinsics_for_solve(const IntrinsicsFile& file, int width, int height, const std::string& source,
                                double max_distortion_share = 0.05);

}  // namespace likeness::calib
