#include "calib/manual_solve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::calib {

const std::vector<uint32_t>& prototype_landmark_vertices() {
  static const std::vector<uint32_t> v = {1,   4,   168, 10,  152, 33,  133, 362, 263, 70,
                                          300, 61,  291, 0,   17,  50,  280, 172, 397, 98};
  return v;
}

ManualSolve solve_manual(const Surface& surface, const std::vector<Landmark>& landmarks, const Intrinsics& intrinsics,
                         const GlassFront& glass, const ManualOptions& options, const Pose* current) {
  std::set<uint32_t> seen;
  std::vector<Correspondence> corr;
  for (const auto& l : landmarks) {
    if (l.vertex >= surface.vertex_count())
      throw Error("landmark vertex " + std::to_string(l.vertex) + " is out of range (the surface has " +
                  std::to_string(surface.vertex_count()) + " vertices)");
    if (!seen.insert(l.vertex).second) throw Error("landmark vertex " + std::to_string(l.vertex) + " is placed twice");
    if (!std::isfinite(l.projector.x()) || !std::isfinite(l.projector.y()))
      throw Error("landmark vertex " + std::to_string(l.vertex) + " has a non-finite position");
    corr.push_back({Vec2::Zero(), l.projector, surface.positions[l.vertex]});
  }
  SolveOptions so;
  so.model = options.model;
  so.free_focal = options.free_focal;
  so.free_centre = options.free_centre;
  so.ransac_threshold_px = 1e9;  // every landmark is the installer's word: no outlier rejection
  so.ransac_sample = int(corr.size());
  so.initial_pose = current;
  const SolveResult r = solve_projector(corr, intrinsics, glass, so);
  ManualSolve m;
  m.projector = r.projector;
  m.residual_px = r.residual_px;
  m.rms_px = r.rms_px;
  m.acceptable = m.rms_px <= options.accept_rms_px;
  if (!m.acceptable) {
    char text[160];
    std::snprintf(text, sizeof text, "landmark RMS %.2f px is above %.2f px: move the landmarks with the largest residuals",
                  m.rms_px, options.accept_rms_px);
    m.reason = text;
  }
  return m;
}

LandmarkSession::LandmarkSession(const Surface& surface, Intrinsics intrinsics, GlassFront glass, ManualOptions options)
    : surface_(surface), intrinsics_(intrinsics), glass_(glass), options_(options) {}

void LandmarkSession::edit(std::vector<Landmark> next) {
  history_.push_back(landmarks_);
  landmarks_ = std::move(next);
  resolve();
}

void LandmarkSession::place(uint32_t vertex, const Vec2& projector) {
  auto next = landmarks_;
  auto it = std::find_if(next.begin(), next.end(), [&](const Landmark& l) { return l.vertex == vertex; });
  if (it == next.end()) next.push_back({vertex, projector});
  else it->projector = projector;
  edit(std::move(next));
}

void LandmarkSession::nudge(uint32_t vertex, const Vec2& delta) {
  auto it = std::find_if(landmarks_.begin(), landmarks_.end(), [&](const Landmark& l) { return l.vertex == vertex; });
  if (it == landmarks_.end()) throw Error("no landmark on vertex " + std::to_string(vertex) + " to nudge");
  place(vertex, it->projector + delta);
}

void LandmarkSession::snap(uint32_t vertex) {
  if (!solve_) throw Error("nothing to snap to: no solve yet (place at least 6 landmarks)");
  if (vertex >= surface_.vertex_count()) throw Error("vertex " + std::to_string(vertex) + " is out of range");
  Vec2 p;
  if (!project_with_model(solve_->projector, glass_, options_.model, surface_.positions[vertex], p))
    throw Error("vertex " + std::to_string(vertex) + " is behind the projector under the current solve");
  place(vertex, p);
}

void LandmarkSession::remove(uint32_t vertex) {
  auto next = landmarks_;
  next.erase(std::remove_if(next.begin(), next.end(), [&](const Landmark& l) { return l.vertex == vertex; }), next.end());
  edit(std::move(next));
}

bool LandmarkSession::undo() {
  if (history_.empty()) return false;
  landmarks_ = history_.back();
  history_.pop_back();
  resolve();
  return true;
}

void LandmarkSession::resolve() {
  error_.clear();
  try {
    const Pose* start = solve_ ? &solve_->projector.pose : nullptr;
    solve_ = solve_manual(surface_, landmarks_, intrinsics_, glass_, options_, start);
  } catch (const Error& e) {
    // Too few or degenerate landmarks: keep the last good solve on screen and say why.
    error_ = e.what();
  }
}

std::vector<Landmark> load_landmarks(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  int number = 0;
  bool header = false;
  std::vector<Landmark> out;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    if (!header) {
      if (line != "likeness-landmarks 1") throw Error(where + "expected 'likeness-landmarks 1'");
      header = true;
      continue;
    }
    std::istringstream fields(line);
    long long vertex = -1;
    double x = 0, y = 0;
    std::string extra;
    if (!(fields >> vertex >> x >> y) || (fields >> extra) || vertex < 0 || !std::isfinite(x) || !std::isfinite(y))
      throw Error(where + "expected 'VERTEX X Y' (a vertex index and two finite pixel coordinates)");
    out.push_back({uint32_t(vertex), Vec2(x, y)});
  }
  if (!header) throw Error(path.string() + ": empty, not a landmark file");
  return out;
}

void save_landmarks(const std::vector<Landmark>& landmarks, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "likeness-landmarks 1\n";
    char text[96];
    for (const auto& l : landmarks) {
      std::snprintf(text, sizeof text, "%u %.4f %.4f\n", l.vertex, l.projector.x(), l.projector.y());
      out << text;
    }
  });
}

}  // namespace likeness::calib
