// likeness calib ...: projector-camera calibration for projecting the face onto a face engraved
// in a glass block (docs/calibration.md). The work is in calib/; this file parses options and
// reports.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/image_io.h"
#include "calib/calibration_file.h"
#include "calib/intrinsics_file.h"
#include "calib/manual_solve.h"
#include "calib/pictures.h"
#include "calib/sim_rig_engine.h"
#include "calib/simulate.h"
#include "calib/surface_export.h"
#include "calib/warp_map.h"
#include "engine/context.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;

calib::Surface surface_from(const std::string& mesh_path) {
  return calib::load_surface(mesh_path.empty() ? mesh::prototype_mesh_path() : fs::path(mesh_path));
}

void parse_size(const std::string& text, int& w, int& h, const char* what) {
  if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw Error(std::string(what) + " '" + text + "' is not WIDTHxHEIGHT (16 to 8192)");
}

void add_simulate(CLI::App& calib_cmd) {
  struct Options {
    std::string preset = "nominal", json, out, mesh, model = "apparent", projector = "640x400", camera = "800x600";
    std::string intrinsics, renderer = "engine", projector_distortion;
    uint64_t seed = 1;
    double incidence = 10.0;
    bool free_focal = false, free_centre = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "simulate", "Run the whole automatic loop (render, decode, solve, verify) on a simulated projector and camera");
  cmd->add_option("--preset", o->preset, "nominal (noise 2, blur 0.7 px), harsh (5, 1.5), very-harsh (8, 2.5), noise-free")
      ->capture_default_str();
  cmd->add_option("--json", o->json, "Write the figures (decode_valid, gross_errors, corr_rms_px, reproj_rms_px, misreg_px, quality, ...)");
  cmd->add_option("--out", o->out, "Folder for calibration.json, warp.warp and the PNG pictures");
  cmd->add_option("--mesh", o->mesh, "Surface mesh (likeness-mesh); default: the prototype face")->check(CLI::ExistingFile);
  cmd->add_option("--model", o->model, "Glass model of the solve: apparent, exact, ignore")->capture_default_str();
  cmd->add_option("--projector", o->projector, "Projector resolution WxH")->capture_default_str();
  cmd->add_option("--camera", o->camera, "Camera resolution WxH")->capture_default_str();
  cmd->add_option("--incidence", o->incidence, "Projector axis to the block's normal, degrees")->capture_default_str()
      ->check(CLI::Range(0.0, 40.0));
  cmd->add_option("--seed", o->seed, "Noise seed (same seed, same results)")->capture_default_str();
  cmd->add_flag("--free-focal", o->free_focal, "Solve the focal length too");
  cmd->add_flag("--free-centre", o->free_centre, "Solve the principal point too");
  cmd->add_option("--intrinsics", o->intrinsics,
                  "Projector intrinsics file (likeness calib intrinsics) for the solve instead of the true ones");
  cmd->add_option("--renderer", o->renderer,
                  "Who renders the camera's view: engine (Vulkan pass) or cpu (the per-pixel reference)")
      ->capture_default_str();
  cmd->add_option("--projector-distortion", o->projector_distortion,
                  "The simulated projector's lens distortion k1,k2,p1,p2[,k3], or 'barrel' (-0.45,0.15,0,0); the solve "
                  "knows it only through --intrinsics");
  cmd->footer("Example: likeness calib simulate --preset nominal --json nominal.json --out sim/");
  cmd->callback([o] {
    calib::SimSettings s = calib::SimSettings::preset(o->preset);
    parse_size(o->projector, s.projector_width, s.projector_height, "--projector");
    parse_size(o->camera, s.camera_width, s.camera_height, "--camera");
    s.incidence_deg = o->incidence;
    s.seed = o->seed;
    if (!o->projector_distortion.empty()) s.projector_distortion = calib::parse_distortion(o->projector_distortion);
    calib::SolveOptions solve;
    solve.model = calib::parse_glass_model(o->model);
    solve.free_focal = o->free_focal;
    solve.free_centre = o->free_centre;
    const calib::Surface surface = surface_from(o->mesh);
    // Free intrinsics start from a guess 3% off in focal length and 2% of the image off centre.
    calib::Intrinsics guess;
    const calib::Intrinsics* guess_ptr = nullptr;
    if (!o->intrinsics.empty()) {
      guess = calib::intrinsics_for_solve(calib::load_intrinsics_file(o->intrinsics), s.projector_width,
                                          s.projector_height, o->intrinsics);
      guess_ptr = &guess;
    } else if (o->free_focal || o->free_centre) {
      guess = calib::make_sim_rig(s, surface).projector.intrinsics;
      if (o->free_focal) { guess.fx *= 1.03; guess.fy *= 1.03; }
      if (o->free_centre) { guess.cx += 0.02 * guess.width; guess.cy -= 0.02 * guess.height; }
      guess_ptr = &guess;
    }
    std::unique_ptr<engine::Context> context;
    calib::GeometryRenderer geometry;  // empty: the CPU reference
    if (calib::parse_sim_renderer(o->renderer) == calib::SimRenderer::Engine) {
      context = std::make_unique<engine::Context>();
      geometry = calib::engine_geometry(*context);
    }
    const calib::SimRun run = calib::run_simulation(s, surface, solve, guess_ptr, {}, geometry);
    const auto& r = run.report;
    std::printf("decode: %.1f%% of lit pixels valid, %.3f%% gross errors, sub-pixel RMS %.3f px (integer %.3f px)\n",
                100 * r.decode_valid, 100 * r.gross_errors, r.corr_rms_px, r.integer_rms_px);
    std::printf("solve (%s): %d correspondences, %d inliers, reprojection RMS %.3f px, misregistration %.4f px\n",
                o->model.c_str(), r.correspondences, r.inliers, r.reproj_rms_px, r.misreg_px);
    std::printf("quality: %s\n", r.quality.grade.c_str());
    for (const auto& reason : r.quality.reasons) std::printf("  - %s\n", reason.c_str());
    std::printf("time: render %.2f s (%s), decode %.2f s, solve %.2f s\n", r.seconds_render,
                context ? context->info().name.c_str() : "cpu", r.seconds_decode, r.seconds_solve);
    if (!o->json.empty()) {
      nlohmann::json j = calib::to_json(r);
      j["preset"] = o->preset;
      j["seed"] = o->seed;
      j["model"] = o->model;
      j["renderer"] = o->renderer;
      const std::string text = j.dump(2) + "\n";
      write_file_atomically(o->json, [&](std::ostream& out) { out << text; });
      std::printf("wrote %s\n", o->json.c_str());
    }
    if (!o->out.empty()) {
      const fs::path dir(o->out);
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) throw Error("cannot create '" + dir.string() + "': " + ec.message());
      calib::Calibration c;
      c.projector_name = "simulated";
      c.projector = r.solve.projector;
      c.glass = r.truth.glass;
      c.model = solve.model;
      c.surface_hash = surface.hash;
      c.surface_source = surface.source;
      c.block_size = surface.block_size;
      const auto corr = calib::make_correspondences(run.decode, run.capture.camera_view, 8);
      c.correspondences = corr;
      c.stats = {"simulated", r.reproj_rms_px, r.correspondences, r.inliers,
                 run.decode.lit_pixels > 0 ? double(run.decode.valid_pixels) / run.decode.lit_pixels : 0.0,
                 r.quality.grade, r.quality.reasons};
      calib::save_calibration(c, dir / "calibration.json");
      calib::save_warp_map(calib::bake_warp_map(c, surface), dir / "warp.warp");
      const auto all = calib::make_correspondences(run.decode, run.capture.camera_view, 2);
      calib::save_picture(calib::residual_map(all, r.solve, s.projector_width, s.projector_height), dir / "residuals.png");
      calib::save_picture(calib::coverage_map(run.capture.frames[0], run.decode), dir / "coverage.png");
      // Overlays: the camera's view of the surface's true edges (green) and of the wireframe the
      // projector casts under a model (white): before = the projector's pose from the glass-free
      // RANSAC start, after = the solved model.
      const auto draw = [&](const calib::Device& projector, calib::GlassModel model, const fs::path& path) {
        cv::Mat frame = cv::Mat::zeros(s.projector_height, s.projector_width, CV_8U);
        frame = calib::wireframe_overlay(frame, surface, projector, r.truth.glass, model, cv::Scalar(255, 255, 255));
        cv::Mat grey;
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
        cv::RNG rng(s.seed);
        const cv::Mat seen = calib::render_camera_frame(s, run.capture, grey, rng);
        calib::save_picture(calib::wireframe_overlay(seen, surface, r.truth.camera, r.truth.glass, calib::GlassModel::Exact,
                                                     cv::Scalar(0, 200, 0)),
                            path);
      };
      calib::SolveOptions naive;
      naive.model = calib::GlassModel::Ignore;
      naive.ransac_threshold_px = 50;
      const auto before = calib::solve_projector(all, r.truth.projector.intrinsics, r.truth.glass, naive);
      draw(before.projector, calib::GlassModel::Ignore, dir / "overlay_before.png");
      draw(r.solve.projector, solve.model, dir / "overlay_after.png");
      std::printf("wrote %s: calibration.json warp.warp residuals.png coverage.png overlay_before.png overlay_after.png\n",
                  dir.string().c_str());
    }
  });
}


void add_export_surface(CLI::App& calib_cmd) {
  struct Options {
    std::string mesh, out;
    double spacing = 0.5;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "export-surface", "Write the engraved surface (mm, block frame) as PLY, OBJ and an engraver point cloud");
  cmd->add_option("--mesh", o->mesh, "Surface mesh (the fitted avatar's); default: the prototype face")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Folder for surface.ply, surface.obj, surface.xyz")->required();
  cmd->add_option("--spacing", o->spacing, "Point-cloud spacing in mm")->capture_default_str();
  cmd->footer("Example: likeness calib export-surface --out block/ --spacing 0.2");
  cmd->callback([o] {
    const calib::Surface surface = surface_from(o->mesh);
    const fs::path dir(o->out);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error("cannot create '" + dir.string() + "': " + ec.message());
    calib::export_ply(surface, dir / "surface.ply");
    calib::export_obj(surface, dir / "surface.obj");
    const size_t points = calib::export_point_cloud(surface, o->spacing, dir / "surface.xyz");
    std::printf("surface %s: block %.1f x %.1f x %.1f mm; wrote surface.ply, surface.obj, surface.xyz (%zu points)\n",
                surface.hash.c_str(), surface.block_size.x(), surface.block_size.y(), surface.block_size.z(), points);
  });
}

void add_manual(CLI::App& calib_cmd) {
  struct Options {
    std::string landmarks, mesh, output, calibration, model = "apparent", name = "projector";
    std::string size = "1280x800";
    double fov = 30.0;
    bool free_focal = false, free_centre = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "manual", "Solve the projector from landmarks placed on the physical face (no camera); accept <= 1.0 px RMS");
  cmd->add_option("--landmarks", o->landmarks, "Landmark file (likeness-landmarks 1: VERTEX X Y per line)")->required();
  cmd->add_option("--mesh", o->mesh, "Surface mesh; default: the prototype face")->check(CLI::ExistingFile);
  cmd->add_option("--projector", o->size, "Projector output resolution WxH")->capture_default_str();
  cmd->add_option("--fov", o->fov, "Vertical field of view guess, degrees (focal length when not solved)")
      ->capture_default_str()->check(CLI::Range(5.0, 120.0));
  cmd->add_option("--intrinsics", o->calibration,
                  "Take the projector intrinsics from a projector intrinsics file (likeness calib intrinsics) or "
                  "from another calibration.json");
  cmd->add_option("--model", o->model, "Glass model: apparent, exact, ignore")->capture_default_str();
  cmd->add_flag("--free-focal", o->free_focal, "Solve the focal length too");
  cmd->add_flag("--free-centre", o->free_centre, "Solve the principal point too");
  cmd->add_option("-o,--output", o->output, "calibration.json to write (only when accepted)")->required();
  cmd->callback([o] {
    const calib::Surface surface = surface_from(o->mesh);
    const auto landmarks = calib::load_landmarks(o->landmarks);
    calib::Intrinsics in;
    calib::GlassFront glass;
    if (!o->calibration.empty() && calib::is_intrinsics_file(read_file(o->calibration))) {
      parse_size(o->size, in.width, in.height, "--projector");
      in = calib::intrinsics_for_solve(calib::load_intrinsics_file(o->calibration), in.width, in.height, o->calibration);
    } else if (!o->calibration.empty()) {
      const calib::Calibration prior = calib::load_calibration(o->calibration);
      in = prior.projector.intrinsics;
      glass = prior.glass;
    } else {
      parse_size(o->size, in.width, in.height, "--projector");
      in.fy = in.fx = 0.5 * in.height / std::tan(0.5 * o->fov * 3.14159265358979323846 / 180.0);
      in.cx = 0.5 * in.width - 0.5;
      in.cy = 0.5 * in.height - 0.5;
    }
    calib::ManualOptions mo;
    mo.model = calib::parse_glass_model(o->model);
    mo.free_focal = o->free_focal;
    mo.free_centre = o->free_centre;
    const calib::ManualSolve m = calib::solve_manual(surface, landmarks, in, glass, mo);
    for (size_t i = 0; i < landmarks.size(); ++i)
      std::printf("landmark %3u: residual %.2f px\n", landmarks[i].vertex, m.residual_px[i]);
    std::printf("RMS %.3f px, focal %.1f px, centre (%.1f, %.1f)\n", m.rms_px, m.projector.intrinsics.fx,
                m.projector.intrinsics.cx, m.projector.intrinsics.cy);
    if (!m.acceptable) throw Error("not accepted: " + m.reason + "; " + o->output + " was not written");
    calib::Calibration c;
    c.projector_name = o->name;
    c.projector = m.projector;
    c.glass = glass;
    c.model = mo.model;
    c.surface_hash = surface.hash;
    c.surface_source = surface.source;
    c.block_size = surface.block_size;
    for (const auto& l : landmarks) c.correspondences.push_back({calib::Vec2::Zero(), l.projector, surface.positions[l.vertex]});
    c.stats = {"manual", m.rms_px, int(landmarks.size()), int(landmarks.size()), 0.0, "good", {}};
    calib::save_calibration(c, o->output);
    std::printf("accepted; wrote %s\n", o->output.c_str());
  });
}

}  // namespace

void add_calib_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("calib", "Projector calibration for a face engraved in a glass block");
  cmd->require_subcommand(1);
  add_simulate(*cmd);
  add_calib_verify(*cmd);
  add_manual(*cmd);
  add_export_surface(*cmd);
  add_calib_manual_window(*cmd);
  add_calib_capture(*cmd);
  add_calib_camera_pose(*cmd);
  add_calib_intrinsics_command(*cmd);
}

}  // namespace likeness::cli
