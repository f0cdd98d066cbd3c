// calib camera-pose on the simulated rig: the camera's true projection of the landmarks, plus
// click noise, gives back the camera (planted truth: the simulator's camera); the file it writes
// drives the capture path's camera view and the verify path's reading of where light landed as
// the simulator's own camera does; too few clicks, a frame of another size, clicks outside the
// frame and sloppy clicks are refused with the reason.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "avatar/common/error.h"
#include "calib/calibration_file.h"
#include "calib/camera_pose.h"
#include "calib/correspondences.h"
#include "calib/pose_solver.h"
#include "calib/refraction.h"
#include "calib/sim_rig.h"
#include "calib/simulate.h"
#include "kiosk/ui/landmark_editor.h"
#include "tests/calib/camera_pose_fixture.h"
#include "tests/calib/sim_fixture.h"
#include "tests/support/expect_error.h"

namespace likeness::calib {
namespace {

namespace fs = std::filesystem;
using test::prototype_surface;
using namespace camera_pose_test;

CameraPoseSolve solve(const std::vector<Landmark>& clicks, const CameraPoseOptions& options = {},
                      const Intrinsics* guess = nullptr) {
  const Intrinsics& in = guess ? *guess : nominal_rig().camera.intrinsics;
  return solve_camera_pose(prototype_surface(), clicks, in.width, in.height, in, nominal_rig().glass, options);
}

TEST(CameraPose, ExactClicksGiveTheSimulatorsCamera) {
  const auto clicks = true_clicks();
  ASSERT_GE(clicks.size(), 14u) << "the simulated camera should see most of the 20 landmarks";
  const PoseError e = pose_error(solve(clicks).solve.projector);
  std::printf("exact clicks (%zu landmarks): vertex reprojection mean %.2e px, position %.2e mm, rotation %.2e deg\n",
              clicks.size(), e.vertex_mean_px, e.position_mm, e.rotation_deg);
  EXPECT_LT(e.vertex_mean_px, 1e-4);
  EXPECT_LT(e.position_mm, 1e-3);
}

// Known intrinsics, 1 px RMS click error, 20 seeds.
TEST(CameraPose, NoisyClicksRecoverThePose) {
  const auto clicks = true_clicks();
  int accepted = 0;
  double sum_rms = 0, sum_vertex = 0, worst_vertex = 0, sum_mm = 0, worst_mm = 0, sum_deg = 0, worst_deg = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    CameraPoseSolve r;
    try {
      r = solve(noisy(clicks, 1.0, seed));
    } catch (const Error& err) {
      std::printf("seed %2llu refused: %s\n", static_cast<unsigned long long>(seed), err.what());
      continue;
    }
    const PoseError e = pose_error(r.solve.projector);
    EXPECT_LE(e.vertex_mean_px, 0.75) << "seed " << seed;
    ++accepted;
    sum_rms += r.solve.rms_px;
    sum_vertex += e.vertex_mean_px;
    worst_vertex = std::max(worst_vertex, e.vertex_mean_px);
    sum_mm += e.position_mm;
    worst_mm = std::max(worst_mm, e.position_mm);
    sum_deg += e.rotation_deg;
    worst_deg = std::max(worst_deg, e.rotation_deg);
  }
  ASSERT_GT(accepted, 0);
  std::printf("1 px RMS clicks, %zu landmarks, %d of 20 accepted: landmark RMS %.3f px; vertex reprojection mean %.3f px "
              "(worst trial %.3f); camera position %.2f mm (worst %.2f), rotation %.3f deg (worst %.3f)\n",
              clicks.size(), accepted, sum_rms / accepted, sum_vertex / accepted, worst_vertex, sum_mm / accepted,
              worst_mm, sum_deg / accepted, worst_deg);
  EXPECT_GE(accepted, 14) << "1 px RMS clicks should mostly pass the 1.0 px rule (expected landmark RMS ~0.9 px)";
}

// --focal-guess: focal 10% off and the centre in the middle; focal and centre solved too.
TEST(CameraPose, FreeFocalAndCentreFromAGuess) {
  const Intrinsics truth = nominal_rig().camera.intrinsics;
  const Intrinsics guess = intrinsics_from_focal(truth.width, truth.height, 1.1 * truth.fx);
  CameraPoseOptions o;
  o.free_focal = o.free_centre = true;
  const CameraPoseSolve exact = solve(true_clicks(), o, &guess);
  const PoseError e0 = pose_error(exact.solve.projector);
  EXPECT_LT(e0.vertex_mean_px, 0.01);
  EXPECT_NEAR(exact.solve.projector.intrinsics.fx, truth.fx, 0.001 * truth.fx);
  const CameraPoseSolve r = solve(noisy(true_clicks(), 1.0, 1), o, &guess);
  const PoseError e = pose_error(r.solve.projector);
  std::printf("free focal + centre (guess %.0f, true %.0f px), 1 px RMS clicks: focal %.1f, centre (%.1f, %.1f) vs "
              "(%.1f, %.1f); landmark RMS %.3f px, vertex reprojection mean %.3f px, position %.2f mm, rotation %.3f deg\n",
              guess.fx, truth.fx, r.solve.projector.intrinsics.fx, r.solve.projector.intrinsics.cx,
              r.solve.projector.intrinsics.cy, truth.cx, truth.cy, r.solve.rms_px, e.vertex_mean_px, e.position_mm,
              e.rotation_deg);
  EXPECT_LE(e.vertex_mean_px, 0.75);
}

TEST(CameraPose, RefusesBadInputWithTheReason) {
  const auto clicks = true_clicks();
  const Intrinsics in = nominal_rig().camera.intrinsics;
  EXPECT_ERROR_CONTAINS(solve_camera_pose(prototype_surface(), clicks, 640, 480, in, nominal_rig().glass),
                        "the camera frame is 640x480 but the camera intrinsics are for 800x600");
  const std::vector<Landmark> five(clicks.begin(), clicks.begin() + 5);
  EXPECT_ERROR_CONTAINS(solve(five), "too few landmarks: 5 clicked, the camera's pose needs at least 6");
  CameraPoseOptions free;
  free.free_focal = true;
  const std::vector<Landmark> seven(clicks.begin(), clicks.begin() + 7);
  EXPECT_ERROR_CONTAINS(solve(seven, free), "needs at least 8 when its focal length");
  auto outside = clicks;
  outside[2].projector = Vec2(812.0, 300.0);
  EXPECT_ERROR_CONTAINS(solve(outside), "outside the 800x600 camera frame");
  // Sloppy clicks (3 px RMS): above the 1.0 px rule, the worst landmark named.
  const std::string sloppy = likeness::test::error_message([&] { solve(noisy(clicks, 3.0, 1)); }, "3 px RMS clicks");
  std::printf("3 px RMS clicks: %s\n", sloppy.c_str());
  EXPECT_NE(sloppy.find("camera pose not accepted: landmark RMS"), std::string::npos) << sloppy;
  EXPECT_NE(sloppy.find("the worst: landmark"), std::string::npos) << sloppy;
}

// The projector's surface point under camera pixel p as `view` reads it (bilinear).
bool surface_at(const SurfaceView& view, const Vec2& p, Vec3& out) {
  const int x0 = int(std::floor(p.x())), y0 = int(std::floor(p.y()));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= view.width || y0 + 1 >= view.height) return false;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx)
      if (!view.hit(x0 + dx, y0 + dy)) return false;
  const double fx = p.x() - x0, fy = p.y() - y0;
  const auto at = [&](int x, int y) { return view.point[view.index(x, y)]; };
  out = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
  return true;
}

struct PathResult {
  double capture_misreg_px = 0;  // the capture path's projector solve against the true projector
  double capture_reproj_px = 0;
  double verify_mean_px = 0, verify_mean_mm = 0;  // what the camera model adds to a verify reading
};

// The capture path (calib capture --camera-model: camera view -> correspondences -> solve) on the
// simulated rig's decoded nominal capture, and the verify path's reading of a spot that landed
// exactly on each landmark, with `camera` as the camera's model.
PathResult through_the_paths(const Calibration& camera) {
  const SimRig& rig = nominal_rig();
  const SimRun& run = test::cached_run("nominal", SimSettings::preset("nominal"));
  const SurfaceView view = camera_view_of(prototype_surface(), camera);
  const SolveResult s = solve_projector(make_correspondences(run.decode, view, 2), rig.projector.intrinsics, rig.glass);
  PathResult r;
  r.capture_misreg_px = misregistration_px(run.capture, rig.projector, s.projector, rig.glass, GlassModel::Apparent);
  r.capture_reproj_px = s.rms_px;
  int n = 0;
  for (uint32_t vertex : prototype_landmark_vertices()) {
    const Vec3& x = prototype_surface().positions[vertex];
    Vec2 seen, at_vertex, at_read;
    Vec3 read;
    if (!seen_by_true_camera(x, seen) || !surface_at(view, seen, read)) continue;
    if (!project_through_glass(rig.projector, rig.glass, x, at_vertex) ||
        !project_through_glass(rig.projector, rig.glass, read, at_read))
      continue;
    r.verify_mean_mm += (read - x).norm();
    r.verify_mean_px += (at_read - at_vertex).norm();
    ++n;
  }
  r.verify_mean_mm /= std::max(n, 1);
  r.verify_mean_px /= std::max(n, 1);
  return r;
}

TEST(CameraPose, FileDrivesCaptureAndVerifyLikeTheSimulatorsCamera) {
  const SimRig& rig = nominal_rig();
  const fs::path dir = fs::temp_directory_path() / ("likeness_camera_pose_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const CameraPoseSolve r = solve(noisy(true_clicks(), 1.0, 1));
  const PoseError e = pose_error(r.solve.projector);
  std::printf("the camera-pose file (seed 1): landmark RMS %.3f px, vertex reprojection mean %.3f px, position %.2f mm\n",
              r.solve.rms_px, e.vertex_mean_px, e.position_mm);
  save_calibration(camera_calibration(prototype_surface(), r, rig.glass, "simulated camera"), dir / "camera.json");
  const Calibration file = load_calibration(dir / "camera.json");
  check_matches(file, prototype_surface().hash, 800, 600, "camera.json");
  EXPECT_EQ(file.stats.method, "camera-pose");

  const PathResult truth = through_the_paths(test::calibration_of(rig.camera, rig.glass, GlassModel::Exact));
  const PathResult got = through_the_paths(file);
  Calibration moved = test::calibration_of(rig.camera, rig.glass, GlassModel::Exact);
  moved.projector.pose.translation += Vec3(2.0, 0, 0);  // negative control: a camera 2 mm off
  const PathResult off = through_the_paths(moved);
  std::printf("capture path, projector misregistration / reprojection: simulator's camera %.4f / %.3f px, camera-pose "
              "file %.4f / %.3f px, camera 2 mm off %.4f / %.3f px\n",
              truth.capture_misreg_px, truth.capture_reproj_px, got.capture_misreg_px, got.capture_reproj_px,
              off.capture_misreg_px, off.capture_reproj_px);
  std::printf("verify path, a spot exactly on each landmark read as: simulator's camera %.3f px / %.3f mm, camera-pose "
              "file %.3f px / %.3f mm, camera 2 mm off %.3f px / %.3f mm\n",
              truth.verify_mean_px, truth.verify_mean_mm, got.verify_mean_px, got.verify_mean_mm, off.verify_mean_px,
              off.verify_mean_mm);
  // Why these bounds (docs/calibration.md, "calib camera-pose"): the camera's click error is now
  // the automatic path's largest one, so "the same result as the simulator's camera" cannot mean
  // 0.03 px; it must mean the automatic path still beats clicking the projector directly (the
  // manual path's 0.48 px at the same click noise) with its solve graded good (reprojection
  // <= 0.5 px), and the verify reading stays within the verify tool's own floor (0.34 px at
  // worst on a true warp). A camera 2 mm off must fail every bound.
  EXPECT_LT(truth.capture_misreg_px, 0.05);
  EXPECT_LT(got.capture_misreg_px, 0.35);
  EXPECT_LT(got.capture_reproj_px, 0.5);
  EXPECT_LT(got.verify_mean_px, 0.4);
  EXPECT_GT(off.capture_misreg_px, 0.35) << "the negative control should fail the capture bound";
  EXPECT_GT(off.capture_reproj_px, 0.5);
  EXPECT_GT(off.verify_mean_px, 0.4) << "the negative control should fail the verify bound";
  fs::remove_all(dir);
}


// The interactive side (calib manual-window --camera-image): the editor in camera mode draws the
// frame under the wireframe, and what it accepts is a camera model as good as camera-pose's.
TEST(CameraPoseEditor, EditorOnTheCameraFrameAcceptsACameraModel) {
  const SimRig& rig = nominal_rig();
  const Intrinsics& in = rig.camera.intrinsics;
  const fs::path out = fs::temp_directory_path() / ("likeness_camera_editor_" + std::to_string(::getpid()) + ".json");
  ManualOptions mo;
  mo.model = GlassModel::Exact;
  ui::LandmarkEditor editor(prototype_surface(), in, rig.glass, mo, ui::initial_projector_pose(prototype_surface(), in),
                            out, "camera", noisy(true_clicks(), 1.0, 1));
  const cv::Mat frame(in.height, in.width, CV_8UC4, cv::Scalar(30, 60, 90, 255));
  EXPECT_THROW(editor.set_background(cv::Mat(480, 640, CV_8UC4)), Error);
  const cv::Mat black = editor.draw();
  editor.set_background(frame);
  const cv::Mat shown = editor.draw();
  // A pixel at the right edge, far from the face and the text: the frame, where it was black.
  EXPECT_EQ(shown.at<cv::Vec4b>(300, 795), cv::Vec4b(30, 60, 90, 255));
  EXPECT_EQ(black.at<cv::Vec4b>(300, 795), cv::Vec4b(0, 0, 0, 255));
  int drawn_over = 0;  // the wireframe and crosses still drawn on top
  for (int y = 0; y < shown.rows; ++y)
    for (int x = 0; x < shown.cols; ++x)
      if (shown.at<cv::Vec4b>(y, x) != cv::Vec4b(30, 60, 90, 255)) ++drawn_over;
  EXPECT_GT(drawn_over, 5000);
  ASSERT_TRUE(editor.accept()) << editor.message();
  const Calibration file = load_calibration(out);
  const PoseError e = pose_error(file.projector);
  std::printf("editor on the camera frame, accepted: vertex reprojection mean %.3f px, capture misregistration %.4f px\n",
              e.vertex_mean_px, through_the_paths(file).capture_misreg_px);
  EXPECT_LE(e.vertex_mean_px, 0.75);
  fs::remove(out);
}

// The command itself, on files like an installer's: one camera frame, the clicks, the camera's
// intrinsics as a calibration file whose projector entry is the camera (or a focal guess).
struct Ran {
  int status = -1;
  std::string output;  // stdout and stderr
};

Ran run(const std::string& args) {
  Ran r;
  FILE* pipe = popen((std::string(LIKENESS_BINARY) + " calib camera-pose " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(CameraPoseCli, WritesTheCameraModelOrRefusesWithTheReason) {
  const SimRig& rig = nominal_rig();
  const fs::path dir = fs::temp_directory_path() / ("likeness_camera_pose_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string d = dir.string() + "/";
  ASSERT_TRUE(cv::imwrite(d + "frame.png", cv::Mat(600, 800, CV_8UC3, cv::Scalar(40, 40, 40))));
  ASSERT_TRUE(cv::imwrite(d + "small.png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(40, 40, 40))));
  const auto clicks = noisy(true_clicks(), 1.0, 1);
  save_landmarks(clicks, dir / "clicks.txt");
  save_landmarks(std::vector<Landmark>(clicks.begin(), clicks.begin() + 5), dir / "five.txt");
  save_calibration(test::calibration_of(rig.camera, rig.glass, GlassModel::Exact), dir / "intrinsics.json");

  const Ran ok = run("--image " + d + "frame.png --points " + d + "clicks.txt --intrinsics " + d +
                     "intrinsics.json -o " + d + "camera.json");
  std::printf("%s", ok.output.c_str());
  ASSERT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("accepted; wrote"), std::string::npos);
  const Calibration file = load_calibration(dir / "camera.json");
  EXPECT_LE(pose_error(file.projector).vertex_mean_px, 0.75);
  EXPECT_LT(through_the_paths(file).capture_misreg_px, 0.35);

  const Ran guessed = run("--image " + d + "frame.png --points " + d + "clicks.txt --focal-guess 1800 -o " + d +
                          "camera_guessed.json");
  ASSERT_EQ(guessed.status, 0) << guessed.output;
  EXPECT_LE(pose_error(load_calibration(dir / "camera_guessed.json").projector).vertex_mean_px, 0.75);

  // Refusals: nothing written, the cause named.
  const auto refused = [&](const std::string& args, const std::string& why) {
    const Ran r = run(args + " -o " + d + "never.json");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "never.json"));
  };
  refused("--image " + d + "small.png --points " + d + "clicks.txt --intrinsics " + d + "intrinsics.json",
          "the camera frame is 640x480 but the camera intrinsics are for 800x600");
  refused("--image " + d + "frame.png --points " + d + "five.txt --intrinsics " + d + "intrinsics.json",
          "five.txt: too few landmarks: 5 clicked");
  refused("--image " + d + "frame.png --points " + d + "clicks.txt", "give --intrinsics FILE or --focal-guess PX");
  refused("--image " + d + "missing.png --points " + d + "clicks.txt --focal-guess 1800", "cannot read the camera frame");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace likeness::calib
