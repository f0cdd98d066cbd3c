#pragma once
// The manual path (no camera): the installer drags landmarks of the surface's wireframe onto the
// physical face in the projector's image; every edit re-solves the pose (and optionally focal
// length and centre) from the landmarks, shows per-point residuals, and accepting is refused
// above 1.0 px RMS. This is the library under the window: the solve, the accept rule and the
// edit history (drag, nudge, snap, undo).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calib/pose_solver.h"
#include "calib/surface.h"

namespace likeness::calib {

struct Landmark {
  uint32_t vertex = 0;  // surface vertex
  Vec2 projector;       // where the installer put it, projector pixels
};

struct ManualOptions {
  GlassModel model = GlassModel::Apparent;
  bool free_focal = false;
  bool free_centre = false;
  double accept_rms_px = 1.0;
};

struct ManualSolve {
  Device projector;
  std::vector<double> residual_px;  // per landmark
  double rms_px = 0;
  bool acceptable = false;
  std::string reason;  // why not acceptable
};

// Throws likeness::Error for fewer than 6 landmarks, a vertex out of range, a vertex used twice,
// or degenerate (collinear; coplanar with free intrinsics) landmarks.
ManualSolve solve_manual(const Surface& surface, const std::vector<Landmark>& landmarks, const Intrinsics& intrinsics,
                         const GlassFront& glass, const ManualOptions& options = {}, const Pose* current = nullptr);

// 20 well-spread landmarks of the 468-vertex prototype face (MediaPipe indices): nose tip and
// bridge, eye corners, brows, mouth corners and lips, chin, cheeks, forehead, jaw.
const std::vector<uint32_t>& prototype_landmark_vertices();

// The installer's edits with undo: each edit re-solves when there are enough landmarks.
class LandmarkSession {
 public:
  LandmarkSession(const Surface& surface, Intrinsics intrinsics, GlassFront glass, ManualOptions options = {});

  void place(uint32_t vertex, const Vec2& projector);      // drag (adds or moves)
  void nudge(uint32_t vertex, const Vec2& delta);          // arrow keys
  void snap(uint32_t vertex);                              // to where the current solve projects it
  void remove(uint32_t vertex);
  bool undo();                                             // false when there is nothing to undo

  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  const std::optional<ManualSolve>& solve() const { return solve_; }
  const std::string& last_error() const { return error_; }  // why the last re-solve did not run

 private:
  void edit(std::vector<Landmark> next);
  void resolve();

  const Surface& surface_;
  Intrinsics intrinsics_;
  GlassFront glass_;
  ManualOptions options_;
  std::vector<Landmark> landmarks_;
  std::vector<std::vector<Landmark>> history_;
  std::optional<ManualSolve> solve_;
  std::string error_;
};

// Landmark file: "likeness-landmarks 1", then one "VERTEX X Y" per line ('#' comments).
std::vector<Landmark> load_landmarks(const std::filesystem::path& path);
void save_landmarks(const std::vector<Landmark>& landmarks, const std::filesystem::path& path);

}  // namespace likeness::calib
