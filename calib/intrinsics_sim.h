#pragma once
// A simulated bench for the one-time projector intrinsics calibration: the projector and a
// camera beside it look at a printed checkerboard (no glass) in several poses; each pose is lit
// by the whole Gray-code sequence and rendered like the face rig's captures (calib/sim_rig.h:
// gamma, black level, ambient light, blur, noise, 8 bits), with the board's print as albedo.
// The truth (the projector's intrinsics and where each corner lies in its image) is known.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/checkerboard.h"
#include "calib/sim_rig.h"

namespace likeness::calib {

// One board pose: tilts about the bench's x and y axes, a shift of the board's centre across
// the projector's footprint (fractions of its half-width / half-height) and along its axis.
struct BoardPlacement {
  double tilt_x_deg = 0, tilt_y_deg = 0;
  double shift_x = 0, shift_y = 0;
  double shift_depth_mm = 0;
};

// `count` well-spread poses (1 to 12): fronto-parallel first, then tilts of 20 to 35 degrees
// across the image, as the printed instructions ask the installer to hold the board.
std::vector<BoardPlacement> spread_board_placements(int count);
// `count` poses that all face the projector squarely (shifted only): the degenerate set in
// which the focal length cannot be told from the board's distance.
std::vector<BoardPlacement> parallel_board_placements(int count);

struct IntrinsicsBench {
  SimSettings capture;           // noise, blur, gamma, camera resolution, seed (projector size from `projector`)
  Intrinsics projector;          // the truth to recover
  double distance_mm = 1000.0;   // projector to the board's centre
  double camera_fill = 1.25;     // camera view height / projector footprint height at the board
  std::vector<BoardPlacement> placements = spread_board_placements(8);
};

struct SimBoardView {
  std::vector<cv::Mat> frames;          // Gray-code order (white, black, patterns)
  std::vector<Vec2> true_projector;     // each board corner in the projector image
  Pose board_to_bench;
};

struct SimBoardCaptures {
  Checkerboard board;   // sized to about 60% of the projector's footprint height
  Device projector, camera;
  std::vector<SimBoardView> views;
};

// Throws likeness::Error when a pose puts a corner outside the projector's or camera's image.
SimBoardCaptures simulate_board_captures(const IntrinsicsBench& bench);

}  // namespace likeness::calib
