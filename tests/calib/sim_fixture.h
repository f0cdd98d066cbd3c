#pragma once
// The prototype face as the engraved surface, simulation runs shared by the calib tests (a run
// takes about a second in the debug build, so each configuration runs once per binary), and the
// calibration a perfect solve of a known projector gives.
#include <map>
#include <string>

#include "calib/calibration_file.h"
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

// A calibration that is `projector` exactly, under the glass `model` (warp maps, verify).
inline calib::Calibration calibration_of(const calib::Device& projector, const calib::GlassFront& glass,
                                         calib::GlassModel model) {
  calib::Calibration c;
  c.projector = projector;
  c.glass = glass;
  c.model = model;
  c.surface_hash = prototype_surface().hash;
  return c;
}

}  // namespace likeness::test
