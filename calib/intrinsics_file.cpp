#include "calib/intrinsics_file.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "calib/json_fields.h"

namespace likeness::calib {

using nlohmann::json;

std::string format_intrinsics_file(const IntrinsicsFile& f) {
  const auto& in = f.fit.intrinsics;
  json j;
  j["format"] = "likeness-projector-intrinsics";
  j["version"] = kIntrinsicsFileVersion;
  j["projector"] = {{"name", f.projector_name}, {"width", in.width}, {"height", in.height}, {"fx", in.fx},
                    {"fy", in.fy}, {"cx", in.cx}, {"cy", in.cy},
                    {"distortion", json::array({in.distortion[0], in.distortion[1], in.distortion[2], in.distortion[3],
                                                in.distortion[4]})}};
  j["uncertainty_px"] = {{"fx", f.fit.fx_std}, {"fy", f.fit.fy_std}, {"cx", f.fit.cx_std}, {"cy", f.fit.cy_std}};
  j["fit"] = {{"method", f.method}, {"rms_px", f.fit.rms_px}, {"poses", f.fit.poses}, {"corners", f.fit.corners},
              {"tilt_spread_deg", f.fit.tilt_spread_deg}, {"dropped_poses", f.fit.dropped}};
  j["board"] = {{"inner_columns", f.board.inner_columns}, {"inner_rows", f.board.inner_rows},
                {"square_mm", f.board.square_mm}};
  return j.dump(1) + "\n";
}

void save_intrinsics_file(const IntrinsicsFile& f, const std::filesystem::path& path) {
  const std::string text = format_intrinsics_file(f);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

bool is_intrinsics_file(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  return j.is_object() && j.contains("format") && j["format"] == "likeness-projector-intrinsics";
}

IntrinsicsFile parse_intrinsics_file(const std::string& text, const std::string& source) {
  const json j =
      parse_calib_json(text, source, "likeness-projector-intrinsics", "projector intrinsics", kIntrinsicsFileVersion);
  const FieldReader rd{source};
  IntrinsicsFile f;
  const json& p = rd.at(j, "projector", "");
  f.projector_name = rd.text(p, "name", "projector.");
  auto& in = f.fit.intrinsics;
  in = read_pinhole(rd, p, 16);
  if (in.cx < -0.5 || in.cy < -0.5 || in.cx > in.width - 0.5 || in.cy > in.height - 0.5)
    rd.fail("projector.cx/cy", "lies outside the image");
  read_distortion(rd, p, in);
  const json& u = rd.at(j, "uncertainty_px", "");
  f.fit.fx_std = rd.number(u, "fx", "uncertainty_px.");
  f.fit.fy_std = rd.number(u, "fy", "uncertainty_px.");
  f.fit.cx_std = rd.number(u, "cx", "uncertainty_px.");
  f.fit.cy_std = rd.number(u, "cy", "uncertainty_px.");
  const json& fit = rd.at(j, "fit", "");
  f.method = rd.text(fit, "method", "fit.");
  f.fit.rms_px = rd.number(fit, "rms_px", "fit.");
  f.fit.poses = rd.integer(fit, "poses", "fit.");
  f.fit.corners = rd.integer(fit, "corners", "fit.");
  f.fit.tilt_spread_deg = rd.number(fit, "tilt_spread_deg", "fit.");
  if (f.fit.rms_px < 0 || f.fit.poses < 1 || f.fit.corners < 1) rd.fail("fit", "has a negative RMS or no poses/corners");
  const json& dropped = rd.at(fit, "dropped_poses", "fit.");
  if (!dropped.is_array()) rd.fail("fit.dropped_poses", "is not an array");
  for (const auto& s : dropped) {
    if (!s.is_string()) rd.fail("fit.dropped_poses", "has an entry that is not a string");
    f.fit.dropped.push_back(s.get<std::string>());
  }
  const json& b = rd.at(j, "board", "");
  f.board.inner_columns = rd.integer(b, "inner_columns", "board.");
  f.board.inner_rows = rd.integer(b, "inner_rows", "board.");
  f.board.square_mm = rd.number(b, "square_mm", "board.");
  try {
    f.board.check();
  } catch (const Error& e) {
    rd.fail("board", e.what());
  }
  return f;
}

IntrinsicsFile load_intrinsics_file(const std::filesystem::path& path) {
  return parse_intrinsics_file(read_file(path), path.string());
}

Intrinsics intrinsics_for_solve(const IntrinsicsFile& f, int width, int height, const std::string& source,
                                double max_distortion_share) {
  const auto& in = f.fit.intrinsics;
  if (in.width != width || in.height != height)
    throw Error(source + ": projector intrinsics are for a " + std::to_string(in.width) + "x" +
                std::to_string(in.height) + " output, not " + std::to_string(width) + "x" + std::to_string(height));
  // The fold check ran when the file was loaded; here the plausibility bound.
  const double moved = in.max_border_displacement_px();
  const double limit = max_distortion_share * std::hypot(double(width), double(height));
  if (moved > limit) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.1f px (limit %.1f px, %.0f%% of the image diagonal)", moved, limit,
                  100 * max_distortion_share);
    throw Error(source + ": the projector's lens distortion moves border pixels by up to " + std::string(buf) +
                ", more than any rectilinear projector lens: switch off keystone correction and digital zoom, and "
                "calibrate again with the board reaching the image's corners");
  }
  return in;
}

}  // namespace likeness::calib
