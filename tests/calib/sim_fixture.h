#pragma once
// The prototype face as the engraved surface, and simulation runs shared by the calib tests
// (a run takes about a second in the debug build, so each configuration runs once per binary).
#include <map>
#include <string>

#include "calib/simulate.h"
#include "calib/surface.h"

namespace likeness::test {

inline const calib::Surface& prototype_surface() {
  static const calib::Surface surface = calib::load_surface(mesh::prototype_mesh_path());
  return surface;
}

inline const calib::SimRun& cached_run(const std::string& key, const calib::SimSettings& settings,
                                       const calib::SolveOptions& solve = {}) {
  static std::map<std::string, calib::SimRun> runs;
  auto it = runs.find(key);
  if (it == runs.end()) it = runs.emplace(key, calib::run_simulation(settings, prototype_surface(), solve)).first;
  return it->second;
}

}  // namespace likeness::test
