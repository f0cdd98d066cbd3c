// likeness calib intrinsics: the one-time projector intrinsics of a projector model from a
// checkerboard lit by the Gray-code sequence in several poses (Moreno-Taubin, calib/
// projector_intrinsics.h), from a folder of captured frames or on the simulated bench; writes
// the projector intrinsics file that `calib simulate` and `calib manual` take with --intrinsics.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "avatar/common/error.h"
#include "calib/intrinsics_file.h"
#include "calib/intrinsics_sim.h"
#include "calib/projector_intrinsics.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;

void parse_pair(const std::string& text, int& a, int& b, const char* what, int lo, int hi) {
  if (std::sscanf(text.c_str(), "%dx%d", &a, &b) != 2 || a < lo || b < lo || a > hi || b > hi)
    throw Error(std::string(what) + " '" + text + "' is not AxB (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
}

// A folder per pose, each holding the camera frames in Gray-code order (white, black, then the
// patterns and inverses) as the only image files, sorted by name.
std::vector<std::pair<std::string, std::vector<cv::Mat>>> load_pose_folders(const fs::path& root, int frame_count) {
  if (!fs::is_directory(root)) throw Error("--frames '" + root.string() + "' is not a folder");
  std::vector<fs::path> poses;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory()) poses.push_back(e.path());
  std::sort(poses.begin(), poses.end());
  if (poses.empty()) throw Error("--frames '" + root.string() + "' holds no pose folders (one folder per board pose)");
  std::vector<std::pair<std::string, std::vector<cv::Mat>>> out;
  for (const auto& pose : poses) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(pose)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
      if (e.is_regular_file() && (ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".bmp")) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (int(files.size()) != frame_count)
      throw Error(pose.string() + ": " + std::to_string(files.size()) + " frames, the projector's Gray code has " +
                  std::to_string(frame_count) + " (white, black, then each pattern and its inverse)");
    std::vector<cv::Mat> frames;
    for (const auto& f : files) {
      cv::Mat m = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
      if (m.empty()) throw Error(f.string() + ": cannot read the image");
      frames.push_back(std::move(m));
    }
    out.emplace_back(pose.filename().string(), std::move(frames));
  }
  return out;
}

void save_pose_folders(const fs::path& root, const calib::SimBoardCaptures& captures) {
  for (size_t v = 0; v < captures.views.size(); ++v) {
    char name[32];
    std::snprintf(name, sizeof name, "pose_%02zu", v);
    const fs::path dir = root / name;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error("cannot create '" + dir.string() + "': " + ec.message());
    for (size_t i = 0; i < captures.views[v].frames.size(); ++i) {
      char file[32];
      std::snprintf(file, sizeof file, "frame_%03zu.png", i);
      if (!cv::imwrite((dir / file).string(), captures.views[v].frames[i]))
        throw Error("cannot write '" + (dir / file).string() + "'");
    }
  }
}

}  // namespace

void add_calib_intrinsics_command(CLI::App& calib_cmd) {
  struct Options {
    std::string simulate, frames, save_frames, output, name = "projector", projector = "640x400", camera = "800x600";
    std::string board = "8x5", projector_distortion;
    double square_mm = 20.0;
    int poses = 12;
    uint64_t seed = 1;
    bool distortion = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "intrinsics", "One-time projector intrinsics from a checkerboard lit by Gray codes in several poses (Moreno-Taubin)");
  auto* sim = cmd->add_option("--simulate", o->simulate,
                              "Simulated bench with this noise preset (nominal, harsh, very-harsh, noise-free); the truth "
                              "is the face rig's projector");
  auto* frames = cmd->add_option("--frames", o->frames,
                                 "Folder with one sub-folder per board pose, each holding its camera frames in Gray-code "
                                 "order (white, black, patterns and inverses), sorted by name");
  sim->excludes(frames);
  cmd->add_option("--projector", o->projector, "Projector resolution WxH")->capture_default_str();
  cmd->add_option("--camera", o->camera, "Simulated camera resolution WxH")->capture_default_str();
  cmd->add_option("--board", o->board, "Inner corners of the printed board, COLUMNSxROWS (--frames)")->capture_default_str();
  cmd->add_option("--square", o->square_mm, "Square size in mm (--frames)")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--poses", o->poses, "Simulated board poses (1 to 12)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Simulated noise seed")->capture_default_str();
  cmd->add_option("--save-frames", o->save_frames, "With --simulate: write the simulated frames in the --frames layout");
  cmd->add_flag("--distortion", o->distortion,
                "Also solve the lens distortion k1 k2 (radial; the face pipeline models it)");
  cmd->add_option("--projector-distortion", o->projector_distortion,
                  "With --simulate: the simulated projector's lens distortion k1,k2,p1,p2[,k3], or 'barrel' (-0.45,0.15,0,0)");
  cmd->add_option("--name", o->name, "Projector model, stored in the file")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Projector intrinsics file to write (only when the fit is accepted)")->required();
  cmd->footer("Examples:\n  likeness calib intrinsics --simulate nominal -o projector.intrinsics\n"
              "  likeness calib intrinsics --frames captures/ --board 8x5 --square 25 --projector 1280x800 -o projector.intrinsics");
  cmd->callback([o] {
    if (o->simulate.empty() && o->frames.empty()) throw Error("give --simulate PRESET or --frames FOLDER");
    int pw = 0, ph = 0;
    parse_pair(o->projector, pw, ph, "--projector", 16, 8192);
    const calib::GrayCode code(pw, ph);
    calib::Checkerboard board;
    std::vector<calib::BoardCorners> corners;
    const calib::Intrinsics* truth = nullptr;
    calib::Intrinsics true_intrinsics;
    std::string method = "gray-code checkerboard";
    if (!o->simulate.empty()) {
      calib::IntrinsicsBench bench;
      bench.capture = calib::SimSettings::preset(o->simulate);
      parse_pair(o->camera, bench.capture.camera_width, bench.capture.camera_height, "--camera", 16, 8192);
      bench.capture.seed = o->seed;
      bench.capture.projector_width = pw;
      bench.capture.projector_height = ph;
      if (!o->projector_distortion.empty())
        bench.capture.projector_distortion = calib::parse_distortion(o->projector_distortion);
      true_intrinsics = calib::make_sim_rig(bench.capture, calib::load_surface(mesh::prototype_mesh_path())).projector.intrinsics;
      bench.projector = true_intrinsics;
      bench.placements = calib::spread_board_placements(o->poses);
      const calib::SimBoardCaptures captures = calib::simulate_board_captures(bench);
      board = captures.board;
      truth = &true_intrinsics;
      method = "simulated";
      if (!o->save_frames.empty()) {
        save_pose_folders(o->save_frames, captures);
        std::printf("wrote %zu pose folders to %s (board %dx%d, square %.3f mm)\n", captures.views.size(),
                    o->save_frames.c_str(), board.inner_columns, board.inner_rows, board.square_mm);
      }
      for (size_t v = 0; v < captures.views.size(); ++v)
        corners.push_back(calib::locate_projector_corners(captures.views[v].frames, code, board, {},
                                                          "pose_" + std::to_string(v)));
    } else {
      parse_pair(o->board, board.inner_columns, board.inner_rows, "--board", 3, 64);
      board.square_mm = o->square_mm;
      for (auto& [name, pose_frames] : load_pose_folders(o->frames, code.frame_count()))
        corners.push_back(calib::locate_projector_corners(pose_frames, code, board, {}, name));
    }
    for (const auto& c : corners)
      std::printf("%s: %s\n", c.name.c_str(),
                  c.problem.empty() ? (std::to_string(c.corner.size()) + " corners in the projector").c_str() : c.problem.c_str());
    calib::IntrinsicsOptions io;
    io.solve_distortion = o->distortion;
    calib::IntrinsicsFile file;
    file.projector_name = o->name;
    file.method = method;
    file.board = board;
    file.fit = calib::calibrate_projector_intrinsics(corners, board, pw, ph, io);
    const auto& p = file.fit;
    std::printf("fx %.2f +- %.2f, fy %.2f +- %.2f, cx %.2f +- %.2f, cy %.2f +- %.2f px; RMS %.3f px over %d corners in %d "
                "poses; boards tilted up to %.1f degrees apart\n",
                p.intrinsics.fx, p.fx_std, p.intrinsics.fy, p.fy_std, p.intrinsics.cx, p.cx_std, p.intrinsics.cy,
                p.cy_std, p.rms_px, p.corners, p.poses, p.tilt_spread_deg);
    if (o->distortion)
      std::printf("distortion k1 %.4g k2 %.4g p1 %.4g p2 %.4g: up to %.3f px on the border\n", p.intrinsics.distortion[0],
                  p.intrinsics.distortion[1], p.intrinsics.distortion[2], p.intrinsics.distortion[3],
                  calib::max_distortion_displacement_px(p));
    if (truth != nullptr) {
      std::printf("truth: fx %.2f cx %.2f cy %.2f; errors fx %+.3f%%, cx %+.2f px, cy %+.2f px\n", truth->fx, truth->cx,
                  truth->cy, 100 * (p.intrinsics.fx / truth->fx - 1), p.intrinsics.cx - truth->cx, p.intrinsics.cy - truth->cy);
      if (truth->distorted())
        std::printf("truth: distortion k1 %.4g k2 %.4g p1 %.4g p2 %.4g: up to %.3f px on the border\n",
                    truth->distortion[0], truth->distortion[1], truth->distortion[2], truth->distortion[3],
                    truth->max_border_displacement_px());
    }
    calib::save_intrinsics_file(file, o->output);
    std::printf("wrote %s\n", o->output.c_str());
  });
}

}  // namespace likeness::cli
