#pragma once
// The simulated intrinsics bench run the way `likeness calib intrinsics --simulate` runs it:
// every board pose rendered, decoded and its corners carried into projector pixels (shared by
// the intrinsics tests and the distorted-projector tests).
#include <string>
#include <vector>

#include "calib/gray_code.h"
#include "calib/intrinsics_sim.h"
#include "calib/projector_intrinsics.h"

namespace likeness::test {

struct BenchRun {
  calib::SimBoardCaptures captures;
  std::vector<calib::BoardCorners> corners;  // one per pose, in pose order
};

inline BenchRun run_bench(const calib::IntrinsicsBench& bench) {
  BenchRun run;
  run.captures = calib::simulate_board_captures(bench);
  const calib::GrayCode code(bench.projector.width, bench.projector.height);
  for (size_t i = 0; i < run.captures.views.size(); ++i)
    run.corners.push_back(calib::locate_projector_corners(run.captures.views[i].frames, code, run.captures.board, {},
                                                          "pose " + std::to_string(i)));
  return run;
}

}  // namespace likeness::test
