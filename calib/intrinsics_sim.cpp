#include "calib/intrinsics_sim.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// The board's print seen by one camera pixel, averaged over 4x4 sub-pixel samples through the
// local uv Jacobian (a hard sample per pixel would alias the square edges the corner finder reads).
float pixel_albedo(const Checkerboard& board, const SurfaceView& view, int x, int y) {
  const auto uv_at = [&](int i, int j, Vec2& out) {
    if (i < 0 || j < 0 || i >= view.width || j >= view.height || !view.hit(i, j)) return false;
    out = view.uv[view.index(i, j)];
    return true;
  };
  const Vec2 uv = view.uv[view.index(x, y)];
  Vec2 a, b, du = Vec2::Zero(), dv = Vec2::Zero();
  if (uv_at(x + 1, y, a) && uv_at(x - 1, y, b)) du = 0.5 * (a - b);
  else if (uv_at(x + 1, y, a)) du = a - uv;
  else if (uv_at(x - 1, y, b)) du = uv - b;
  if (uv_at(x, y + 1, a) && uv_at(x, y - 1, b)) dv = 0.5 * (a - b);
  else if (uv_at(x, y + 1, a)) dv = a - uv;
  else if (uv_at(x, y - 1, b)) dv = uv - b;
  const Vec2 lo = board.paper_lo(), size = board.paper_hi() - board.paper_lo();
  float sum = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const Vec2 s = uv + du * ((i + 0.5) / 4 - 0.5) + dv * ((j + 0.5) / 4 - 0.5);
      sum += board.albedo(lo.x() + s.x() * size.x(), lo.y() + s.y() * size.y());
    }
  return sum / 16.0f;
}

}  // namespace

std::vector<BoardPlacement> spread_board_placements(int count) {
  static const BoardPlacement kAll[] = {
      {0, 0, 0, 0, 0},          {30, 0, 0.3, 0, 0},      {-30, 0, -0.3, 0, 60},  {0, 30, 0, 0.3, -60},
      {0, -30, 0, -0.3, 0},     {22, 22, -0.3, -0.25, 80}, {-22, 25, 0.3, 0.25, -80}, {25, -22, 0.3, -0.25, 0},
      {-25, -20, -0.3, 0.25, 40}, {35, 10, 0, 0.2, -40},  {10, -35, 0.2, 0, 40},   {-10, 35, -0.2, 0, 0}};
  if (count < 1 || count > 12) throw Error("simulated board poses: " + std::to_string(count) + " (1 to 12)");
  return {std::begin(kAll), std::begin(kAll) + count};
}

std::vector<BoardPlacement> parallel_board_placements(int count) {
  if (count < 1 || count > 12) throw Error("simulated board poses: " + std::to_string(count) + " (1 to 12)");
  std::vector<BoardPlacement> out;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / count;
    out.push_back({0, 0, 0.3 * std::cos(a), 0.3 * std::sin(a), 60.0 * ((i % 3) - 1)});
  }
  return out;
}

SimBoardCaptures simulate_board_captures(const IntrinsicsBench& bench) {
  const Intrinsics& pin = bench.projector;
  if (pin.width < 16 || pin.height < 16 || !(pin.fx > 0) || !(pin.fy > 0))
    throw Error("simulated bench: the projector's intrinsics are not usable");
  if (bench.placements.empty()) throw Error("simulated bench: no board poses");
  SimBoardCaptures out;
  const double footprint_h = pin.height * bench.distance_mm / pin.fy;
  const double footprint_w = pin.width * bench.distance_mm / pin.fx;
  Checkerboard& board = out.board;
  board.square_mm = 0.6 * footprint_h / (board.inner_rows + 1 + 2 * board.margin_squares);

  SimRig rig;
  // No glass on the bench: a front face far behind everything leaves every point outside it.
  rig.glass.point = Vec3(0, 0, -1e6);
  rig.glass.index = 1.0;
  rig.projector.intrinsics = pin;
  rig.projector.pose = Pose::look_at(Vec3(0, 0, bench.distance_mm), Vec3::Zero(), Vec3::UnitY());
  const int cw = bench.capture.camera_width, ch = bench.capture.camera_height;
  const double cf = ch * bench.distance_mm / (bench.camera_fill * footprint_h);
  rig.camera.intrinsics = {cw, ch, cf, cf, 0.5 * cw - 0.5, 0.5 * ch - 0.5};
  // Beside the projector, as on a calibration bench; looking at the board's mean position.
  rig.camera.pose = Pose::look_at(Vec3(0.15 * bench.distance_mm, -0.05 * bench.distance_mm, bench.distance_mm),
                                  Vec3::Zero(), Vec3::UnitY());
  out.projector = rig.projector;
  out.camera = rig.camera;

  SimSettings settings = bench.capture;
  settings.projector_width = pin.width;
  settings.projector_height = pin.height;
  const GrayCode code(pin.width, pin.height);
  cv::RNG rng(settings.seed);
  // Board frame x along the bench's x, y along -y (down the images), z away from the devices.
  Mat3 facing = Mat3::Identity();
  facing(1, 1) = -1;
  facing(2, 2) = -1;
  const Vec3 board_centre((board.inner_columns - 1) * 0.5 * board.square_mm,
                          (board.inner_rows - 1) * 0.5 * board.square_mm, 0);
  for (size_t v = 0; v < bench.placements.size(); ++v) {
    const BoardPlacement& p = bench.placements[v];
    SimBoardView view;
    const Mat3 tilt = (Eigen::AngleAxisd(p.tilt_x_deg * kDegree, Vec3::UnitX()) *
                       Eigen::AngleAxisd(p.tilt_y_deg * kDegree, Vec3::UnitY())).toRotationMatrix();
    view.board_to_bench.rotation = tilt * facing;
    const Vec3 centre(p.shift_x * 0.5 * footprint_w, p.shift_y * 0.5 * footprint_h, p.shift_depth_mm);
    view.board_to_bench.translation = centre - view.board_to_bench.rotation * board_centre;
    for (int k = 0; k < board.corner_count(); ++k) {
      const Vec3 X = view.board_to_bench.to_device(board.corner(k));
      Vec2 pp, cp;
      if (!rig.projector.project(X, pp) || !pin.contains(pp) || !rig.camera.project(X, cp) ||
          !rig.camera.intrinsics.contains(cp))
        throw Error("simulated bench: board pose " + std::to_string(v) + " puts corner " + std::to_string(k) +
                    " outside the projector's or the camera's image");
      view.true_projector.push_back(pp);
    }
    const Surface paper = make_board_surface(board, view.board_to_bench);
    SimCapture geometry = simulate_geometry(rig, paper);
    for (int y = 0; y < ch; ++y)
      for (int x = 0; x < cw; ++x)
        if (geometry.lit.at<uint8_t>(y, x)) geometry.shade.at<float>(y, x) *= pixel_albedo(board, geometry.camera_view, x, y);
    view.frames.reserve(size_t(code.frame_count()));
    for (int i = 0; i < code.frame_count(); ++i)
      view.frames.push_back(render_camera_frame(settings, geometry, code.frame(i), rng));
    out.views.push_back(std::move(view));
  }
  return out;
}

}  // namespace likeness::calib
