// likeness calib manual-window and likeness calib capture: the calibration paths that need the
// projector's output, as windows on its monitor (kiosk/ui). Bad input (files, monitor, camera)
// is refused before a window opens.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "calib/calibration_file.h"
#include "calib/camera_capture.h"
#include "calib/camera_pose.h"
#include "calib/gray_code.h"
#include "calib/intrinsics_file.h"
#include "calib/manual_solve.h"
#include "calib/pictures.h"
#include "calib/refraction.h"
#include "calib/sim_rig.h"
#include "calib/sim_rig_engine.h"
#include "calib/simulate.h"
#include "calib/surface.h"
#include "calib/surface_view.h"
#include "calib/verify_crosses.h"
#include "calib/warp_map.h"
#include "engine/context.h"
#include "engine/warp_pass.h"
#include "kiosk/cli/commands.h"
#include "kiosk/ui/canvas_window.h"
#include "kiosk/ui/capture_solve.h"
#include "kiosk/ui/landmark_editor.h"

namespace likeness::cli {
namespace {

namespace fs = std::filesystem;

calib::Surface load_calib_surface(const std::string& mesh_path) {
  return calib::load_surface(mesh_path.empty() ? mesh::prototype_mesh_path() : fs::path(mesh_path));
}

void parse_wxh(const std::string& text, int& w, int& h, const char* what) {
  if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw Error(std::string(what) + " '" + text + "' is not WIDTHxHEIGHT (16 to 8192)");
}

window::MonitorInfo monitor_at(uint32_t index) {
  const auto monitors = window::list_monitors();
  if (index >= monitors.size())
    throw Error("monitor " + std::to_string(index) + " does not exist (" + std::to_string(monitors.size()) +
                " connected; likeness info lists them)");
  return monitors[index];
}

window::WindowOptions projector_window(uint32_t monitor, int width, int height, bool windowed, const std::string& title) {
  window::WindowOptions wo;
  wo.fullscreen = !windowed;
  wo.monitor = monitor;
  wo.width = uint32_t(width);
  wo.height = uint32_t(height);
  wo.title = title;
  wo.resizable = false;
  return wo;
}

// The verify pattern through the warp, offscreen (the engine's warp pass), as RGBA.
cv::Mat warp_verify_pattern(engine::Context& context, const calib::WarpMap& map, const RgbaImage& texture) {
  engine::Pixels px;
  try {
    px = engine::render_warp_offscreen(context, {uint32_t(map.width), uint32_t(map.height), map.uvm},
                                       {texture.width, texture.height, texture.pixels});
  } catch (const std::invalid_argument& e) {
    throw Error(e.what());
  }
  return cv::Mat(int(px.height), int(px.width), CV_8UC4, px.rgba.data()).clone();
}

// Against the simulated rig's true projector: where the calibration puts each landmark vs where
// the true projector does, in projector pixels and (through the true projector's view) in mm.
void report_against_simulated_truth(const calib::Surface& surface, const calib::Calibration& c, const std::string& preset) {
  calib::SimSettings s = calib::SimSettings::preset(preset);
  s.projector_width = c.output_width();
  s.projector_height = c.output_height();
  const calib::SimRig rig = calib::make_sim_rig(s, surface);
  const calib::SurfaceView truth_view = calib::view_surface(
      surface, c.output_width(), c.output_height(), rig.projector.pose.centre(),
      [&](const calib::Vec3& x, calib::Vec2& p) { return calib::project_through_glass(rig.projector, rig.glass, x, p); });
  double sum_px = 0, sum_mm = 0;
  int n = 0;
  for (uint32_t v : calib::prototype_landmark_vertices()) {
    calib::Vec2 cal, tru;
    if (!calib::project_with_model(c.projector, c.glass, c.model, surface.positions[v], cal) ||
        !calib::project_through_glass(rig.projector, rig.glass, surface.positions[v], tru) ||
        !c.projector.intrinsics.contains(cal))
      continue;
    // The surface's local mm per projector pixel (the true projector's view, finite
    // differences at the nearest pixel) turns the pixel error into mm on the surface.
    const int x0 = int(std::lround(cal.x())), y0 = int(std::lround(cal.y()));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= truth_view.width || y0 + 1 >= truth_view.height) continue;
    if (!truth_view.hit(x0, y0) || !truth_view.hit(x0 + 1, y0) || !truth_view.hit(x0, y0 + 1)) continue;
    const calib::Vec3 p00 = truth_view.point[truth_view.index(x0, y0)];
    const calib::Vec3 dx = truth_view.point[truth_view.index(x0 + 1, y0)] - p00;
    const calib::Vec3 dy = truth_view.point[truth_view.index(x0, y0 + 1)] - p00;
    const calib::Vec2 e = cal - tru;
    sum_mm += (dx * e.x() + dy * e.y()).norm();
    sum_px += (cal - tru).norm();
    ++n;
  }
  if (n == 0) throw Error("verify: no landmark lands on the surface under this calibration");
  std::printf("landmarks: %d, mean error %.3f px on the projector, %.3f mm on the surface\n", n, sum_px / n,
              sum_mm / n);
}

}  // namespace

void add_calib_verify(CLI::App& calib_cmd) {
  struct Options {
    std::string calibration, mesh, output, preset, camera, camera_model, json;
    uint32_t texture_size = 1024, monitor = 0;
    bool window = false, windowed = false;
    double seconds = 0, exposure = -6, gain = 0;
    int latency_ms = 150, discard = 2;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "verify", "Project the texture-space checker and landmark crosses through the calibration's warp (PNG, the "
                "projector's monitor) and measure where the crosses land with a camera");
  cmd->add_option("--calibration", o->calibration, "calibration.json")->required();
  cmd->add_option("--mesh", o->mesh, "Surface mesh; default: the prototype face")->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Output PNG (the projector image)")->required();
  cmd->add_option("--simulated", o->preset,
                  "Measure against a simulated rig with this preset's true projector: landmark error in "
                  "projector pixels and mm on the surface; with --camera, the simulated rig's camera is the model");
  auto* window_flag = cmd->add_flag("--window", o->window, "Show it fullscreen on the projector's monitor (Esc closes)");
  cmd->add_option("--monitor", o->monitor, "With --window: the projector's monitor")->capture_default_str();
  cmd->add_flag("--windowed", o->windowed, "With --window: a window of the projector's size instead of fullscreen");
  cmd->add_option("--seconds", o->seconds, "With --window: close after this many seconds (default: on Esc)")
      ->check(CLI::NonNegativeNumber);
  auto* camera_opt = cmd->add_option("--camera", o->camera,
                                     "Measure with this camera (index, device path or video file): a spot at each "
                                     "landmark, one at a time, then a dark and a white frame are shown and grabbed");
  camera_opt->needs(window_flag);
  cmd->add_option("--camera-model", o->camera_model,
                  "With --camera: the camera's model and pose relative to the block (a calibration file whose projector "
                  "entry is the camera)");
  cmd->add_option("--latency-ms", o->latency_ms, "With --camera: wait after each frame is on screen")
      ->capture_default_str()->check(CLI::Range(0, 5000));
  cmd->add_option("--discard", o->discard, "With --camera: buffered camera frames dropped per pattern")
      ->capture_default_str()->check(CLI::Range(0, 30));
  cmd->add_option("--exposure", o->exposure, "With --camera: locked exposure (backend units)")->capture_default_str();
  cmd->add_option("--gain", o->gain, "With --camera: locked gain")->capture_default_str();
  cmd->add_option("--json", o->json, "With --camera: write the per-landmark errors here");
  cmd->footer("Examples: likeness calib verify --calibration sim/calibration.json -o verify.png --simulated nominal\n"
              "          likeness calib verify --calibration rig/calibration.json -o verify.png --window --monitor 1 "
              "--camera 0 --camera-model camera.json");
  cmd->callback([o] {
    const calib::Surface surface = load_calib_surface(o->mesh);
    const calib::Calibration c = calib::load_calibration(o->calibration);
    calib::check_matches(c, surface.hash, c.output_width(), c.output_height(), o->calibration);
    // The camera and its model first: a missing camera or model fails before anything is shown or written.
    std::optional<calib::VerifyCamera> verify_camera;
    std::unique_ptr<calib::CameraCapture> camera;
    if (!o->camera.empty()) {
      calib::Device cam;
      calib::GlassFront cam_glass;
      if (!o->camera_model.empty()) {
        const calib::Calibration model = calib::load_calibration(o->camera_model);
        calib::check_matches(model, surface.hash, model.output_width(), model.output_height(), o->camera_model);
        cam = model.projector;
        cam_glass = model.glass;
      } else if (!o->preset.empty()) {
        const calib::SimRig rig = calib::make_sim_rig(calib::SimSettings::preset(o->preset), surface);
        cam = rig.camera;
        cam_glass = rig.glass;
      } else {
        throw Error("the camera's model is needed to know where it sees the surface: give --camera-model FILE (or "
                    "--simulated PRESET for the simulated rig's camera)");
      }
      calib::CameraSettings cs;
      cs.device = o->camera;
      cs.exposure = o->exposure;
      cs.gain = o->gain;
      cs.projector_latency = std::chrono::milliseconds(o->latency_ms);
      cs.discard_frames = o->discard;
      camera = std::make_unique<calib::CameraCapture>(cs);
      std::printf("%s\n", camera->describe().c_str());
      verify_camera = calib::make_verify_camera(surface, cam, cam_glass);
    }
    if (o->window && !o->windowed) {
      const window::MonitorInfo monitor = monitor_at(o->monitor);
      if (monitor.width != c.output_width() || monitor.height != c.output_height())
        std::fprintf(stderr,
                     "likeness: warning: monitor %u is %dx%d, the calibration is for %dx%d: the image is scaled and "
                     "misregisters\n",
                     o->monitor, monitor.width, monitor.height, c.output_width(), c.output_height());
    }

    const calib::WarpMap map = calib::bake_warp_map(c, surface);
    const auto& landmarks = calib::prototype_landmark_vertices();
    cv::Mat shown;
    std::vector<cv::Mat> measuring;  // with a camera: each landmark's spot alone, then black, then white
    std::string device;
    {
      engine::Context context;
      device = context.info().name;
      shown = warp_verify_pattern(context, map, calib::verify_texture(surface, landmarks, o->texture_size, true));
      if (camera) {
        for (uint32_t v : landmarks)
          measuring.push_back(warp_verify_pattern(context, map, calib::verify_spot_texture(surface, v, o->texture_size, c)));
        measuring.emplace_back(shown.size(), CV_8UC4, cv::Scalar(0, 0, 0, 255));
        // White wherever the warp puts the surface (nothing is lit off it in use either).
        cv::Mat white(shown.size(), CV_8UC4, cv::Scalar(0, 0, 0, 255));
        for (int y = 0; y < map.height; ++y)
          for (int x = 0; x < map.width; ++x)
            if (map.valid(x, y)) white.at<cv::Vec4b>(y, x) = cv::Vec4b(255, 255, 255, 255);
        measuring.push_back(white);
      }
    }

    std::optional<calib::VerifyMeasurement> measured;
    if (o->window) {
      ui::CanvasWindow window(
          projector_window(o->monitor, c.output_width(), c.output_height(), o->windowed, "likeness calib verify"));
      if (camera) {
        std::vector<cv::Mat> frames = camera->capture(measuring, [&](const cv::Mat& pattern) {
          for (const ui::UiEvent& e : window.wait_events(0.0))
            if ((e.type == ui::UiEvent::Type::KeyDown && e.key == ui::Key::Escape) || e.type == ui::UiEvent::Type::Close)
              throw Error("verify cancelled during the measurement; nothing was written");
          if (!window.present_and_wait(pattern)) throw Error("the projector window could not show the verify pattern");
        });
        const cv::Mat white = frames.back();
        frames.pop_back();
        const cv::Mat dark = frames.back();
        frames.pop_back();
        measured = calib::measure_verify_crosses(frames, dark, white, surface, *verify_camera, c, landmarks);
      }
      const auto t0 = std::chrono::steady_clock::now();
      bool quit = false, dirty = true;
      while (!quit && !window.should_close()) {
        for (const ui::UiEvent& e : window.wait_events(dirty ? 0.0 : 0.05)) {
          if ((e.type == ui::UiEvent::Type::KeyDown && e.key == ui::Key::Escape) || e.type == ui::UiEvent::Type::Close)
            quit = true;
          if (e.type == ui::UiEvent::Type::Resized) dirty = true;
        }
        if (dirty && window.present(shown)) dirty = false;
        if (o->seconds > 0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= o->seconds)
          quit = true;
      }
      std::printf("window: %llu frames presented (%s)\n", static_cast<unsigned long long>(window.frames_presented()),
                  window.device_name().c_str());
    }

    RgbaImage out{uint32_t(shown.cols), uint32_t(shown.rows),
                  std::vector<uint8_t>(shown.data, shown.data + shown.total() * shown.elemSize())};
    save_png(out, o->output);
    std::printf("wrote %s (%dx%d, %zu of %d pixels on the surface, %s)\n", o->output.c_str(), shown.cols, shown.rows,
                map.valid_count(), shown.cols * shown.rows, device.c_str());
    if (measured) {
      std::printf("camera: %d of %zu landmarks measured; error mean %.3f px on the projector (max %.3f), %.3f mm on "
                  "the surface (max %.3f)\n",
                  measured->found, measured->crosses.size(), measured->mean_px, measured->max_px, measured->mean_mm,
                  measured->max_mm);
      for (const auto& x : measured->crosses)
        if (!x.found)
          std::printf("  landmark %u: not measured (no spot seen near camera pixel (%.1f, %.1f), or the camera does not "
                      "see all around it lit)\n",
                      x.vertex, x.camera_expected.x(), x.camera_expected.y());
      if (!o->json.empty()) {
        nlohmann::json j;
        j["found"] = measured->found;
        j["mean_px"] = measured->mean_px;
        j["max_px"] = measured->max_px;
        j["mean_mm"] = measured->mean_mm;
        j["max_mm"] = measured->max_mm;
        for (const auto& x : measured->crosses)
          j["landmarks"].push_back({{"vertex", x.vertex}, {"found", x.found}, {"error_px", x.error_px},
                                    {"error_mm", x.error_mm}, {"camera", {x.camera_seen.x(), x.camera_seen.y()}}});
        const std::string text = j.dump(2) + "\n";
        write_file_atomically(o->json, [&](std::ostream& os) { os << text; });
      }
    }
    if (!o->preset.empty()) report_against_simulated_truth(surface, c, o->preset);
  });
}

void add_calib_manual_window(CLI::App& calib_cmd) {
  struct Options {
    std::string output, mesh, intrinsics, landmarks, save_landmarks, model = "apparent", name = "projector", size;
    std::string camera_image;
    double fov = 30.0;
    uint32_t monitor = 0;
    bool free_focal = false, free_centre = false, windowed = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "manual-window",
      "The manual path on the projector: drag landmarks onto the physical face over the live wireframe; "
      "Enter accepts (<= 1.0 px RMS) and writes the calibration");
  cmd->add_option("-o,--output", o->output, "calibration.json to write when accepted")->required();
  cmd->add_option("--monitor", o->monitor, "The projector's monitor (fullscreen there)")->capture_default_str();
  cmd->add_option("--projector", o->size, "Projector output resolution WxH; default: the monitor's mode");
  cmd->add_option("--mesh", o->mesh, "Surface mesh; default: the prototype face")->check(CLI::ExistingFile);
  cmd->add_option("--fov", o->fov, "Vertical field of view guess, degrees (focal length when not solved)")
      ->capture_default_str()->check(CLI::Range(5.0, 120.0));
  cmd->add_option("--intrinsics", o->intrinsics,
                  "A projector intrinsics file (calib intrinsics), or a calibration to start from: its "
                  "intrinsics, glass and pose (e.g. last session's)");
  cmd->add_option("--landmarks", o->landmarks, "Start from these landmarks (likeness-landmarks 1) instead of the "
                                               "first estimate's projection");
  cmd->add_option("--save-landmarks", o->save_landmarks, "Also write the accepted landmarks (likeness-landmarks 1)");
  auto* model_opt = cmd->add_option("--model", o->model, "Glass model: apparent, exact, ignore (with --camera-image: "
                                                       "exact unless given)")->capture_default_str();
  cmd->add_option("--name", o->name, "Projector model name recorded in the file")->capture_default_str();
  cmd->add_flag("--free-focal", o->free_focal, "Solve the focal length too");
  cmd->add_flag("--free-centre", o->free_centre, "Solve the principal point too");
  cmd->add_flag("--windowed", o->windowed, "A window of the projector's size instead of fullscreen (trying it on a desktop)");
  cmd->add_option("--camera-image", o->camera_image,
                  "The camera's model instead (for calib capture / verify --camera-model): drag the landmarks onto "
                  "the face in this camera frame, in a window of its size; --intrinsics: the camera's")
      ->check(CLI::ExistingFile);
  cmd->footer(
      "Mouse: drag a cross onto its feature on the face (hold Shift: 1/4 speed). Keys: arrows nudge 1 px\n"
      "(Shift: 0.25 px), n snap to the current solve, Tab / Shift+Tab next / previous landmark, z or Ctrl+Z\n"
      "undo, Enter accept, Esc quit without writing.\n"
      "Example: likeness calib manual-window --monitor 1 -o calibration.json");
  cmd->callback([o, model_opt] {
    const calib::Surface surface = load_calib_surface(o->mesh);
    calib::ManualOptions mo;
    // The camera is seen through with the exact refraction by capture and verify (calib/camera_pose.h).
    mo.model = !o->camera_image.empty() && model_opt->count() == 0 ? calib::GlassModel::Exact
                                                                    : calib::parse_glass_model(o->model);
    mo.free_focal = o->free_focal;
    mo.free_centre = o->free_centre;
    std::vector<calib::Landmark> landmarks;
    if (!o->landmarks.empty()) landmarks = calib::load_landmarks(o->landmarks);

    const window::MonitorInfo monitor = monitor_at(o->monitor);
    int width = monitor.width, height = monitor.height;
    if (!o->size.empty()) parse_wxh(o->size, width, height, "--projector");
    bool windowed = o->windowed;
    cv::Mat camera_frame;  // camera mode: the background, and its size is the image's
    if (!o->camera_image.empty()) {
      const cv::Mat frame = cv::imread(o->camera_image, cv::IMREAD_COLOR);
      if (frame.empty()) throw Error("cannot read the camera frame '" + o->camera_image + "'");
      cv::cvtColor(frame, camera_frame, cv::COLOR_BGR2RGBA);
      width = frame.cols;
      height = frame.rows;
      windowed = true;  // a desktop window: the frame's pixels are not the projector's
    }
    calib::Intrinsics in;
    calib::GlassFront glass;
    std::optional<calib::Pose> start;
    if (!o->intrinsics.empty() && calib::is_intrinsics_file(read_file(o->intrinsics))) {
      // The projector model's one-time intrinsics (calib intrinsics): the pose starts from the guess.
      in = calib::intrinsics_for_solve(calib::load_intrinsics_file(o->intrinsics), width, height, o->intrinsics);
    } else if (!o->intrinsics.empty()) {
      const calib::Calibration prior = calib::load_calibration(o->intrinsics);
      in = prior.projector.intrinsics;
      glass = prior.glass;
      if (prior.surface_hash == surface.hash) start = prior.projector.pose;  // another surface: its pose means nothing here
      if (o->size.empty()) {
        width = in.width;
        height = in.height;
      }
      if (in.width != width || in.height != height)
        throw Error("'" + o->intrinsics + "' is for a " + std::to_string(in.width) + "x" + std::to_string(in.height) +
                    " output, not " + std::to_string(width) + "x" + std::to_string(height));
    } else {
      in = ui::intrinsics_from_fov(width, height, o->fov);
    }
    if (!camera_frame.empty() && (in.width != camera_frame.cols || in.height != camera_frame.rows))
      throw Error("the camera frame '" + o->camera_image + "' is " + std::to_string(camera_frame.cols) + "x" +
                  std::to_string(camera_frame.rows) + " but the intrinsics '" + o->intrinsics + "' are for " +
                  std::to_string(in.width) + "x" + std::to_string(in.height));
    if (!windowed && (width != monitor.width || height != monitor.height))
      throw Error("the projector output " + std::to_string(width) + "x" + std::to_string(height) + " is not monitor " +
                  std::to_string(o->monitor) + "'s mode (" + std::to_string(monitor.width) + "x" +
                  std::to_string(monitor.height) + "): fullscreen pixels would not be projector pixels (use --windowed "
                  "to try it in a window)");
    ui::LandmarkEditor editor(surface, in, glass, mo, start ? *start : ui::initial_projector_pose(surface, in), o->output,
                              o->name, landmarks);
    if (!camera_frame.empty()) editor.set_background(camera_frame);

    ui::CanvasWindow window(projector_window(o->monitor, width, height, windowed,
                                             camera_frame.empty() ? "likeness calib manual-window"
                                                                  : "likeness calib manual-window (camera frame)"));
    bool dirty = true, announced = false, accepted = false, quit = false;
    while (!quit) {
      for (const ui::UiEvent& e : window.wait_events(dirty ? 0.0 : 0.5)) {
        const auto command = editor.handle(e);
        if (command == ui::LandmarkEditor::Command::Accepted) accepted = quit = true;
        if (command == ui::LandmarkEditor::Command::Quit) quit = true;
        if (e.type == ui::UiEvent::Type::KeyDown && e.key == ui::Key::Enter && !accepted) {
          std::printf("%s\n", editor.message().c_str());  // the refusal's reason, for the terminal too
          std::fflush(stdout);
        }
        dirty = true;
        if (quit) break;
      }
      if (quit) break;
      if (dirty && window.present(editor.draw())) {
        dirty = false;
        if (!announced) {
          std::printf("window ready: %dx%d on monitor %u, %zu landmarks\n", width, height, o->monitor,
                      editor.session().landmarks().size());
          std::fflush(stdout);
          announced = true;
        }
      }
    }
    if (!accepted) {
      std::fprintf(stderr, "likeness: quit without accepting; %s was not written\n", o->output.c_str());
      return;
    }
    if (!o->save_landmarks.empty()) calib::save_landmarks(editor.session().landmarks(), o->save_landmarks);
    std::printf("%s\n", editor.message().c_str());
  });
}

void add_calib_capture(CLI::App& calib_cmd) {
  struct Options {
    std::string camera = "0", camera_model, simulated, intrinsics, model = "apparent", name = "projector", out, size, mesh;
    std::string renderer = "engine";
    double fov = 30.0, exposure = -6, gain = 0;
    int latency_ms = 150, discard = 2;
    uint32_t monitor = 0;
    bool free_focal = false, free_centre = false, windowed = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "capture", "The automatic path: Gray-code patterns fullscreen on the projector, grabbed by a camera, decoded "
                 "and solved; writes the calibration like `calib simulate --out`");
  cmd->add_option("--camera", o->camera, "Camera index, device path, or a video file of a capture")->capture_default_str();
  auto* model_opt = cmd->add_option("--camera-model", o->camera_model,
                                    "The camera's model and pose relative to the block (a calibration file whose "
                                    "projector entry is the camera)");
  auto* sim_opt = cmd->add_option("--simulated", o->simulated,
                                  "Use the simulated rig of this preset (nominal, harsh, ...) for the camera's model, "
                                  "the projector's intrinsics and the glass (a recorded simulated capture)");
  model_opt->excludes(sim_opt);
  cmd->add_option("--renderer", o->renderer,
                  "With --simulated: who renders the simulated camera's view of the truth, engine (Vulkan) or cpu")
      ->capture_default_str();
  cmd->add_option("--monitor", o->monitor, "The projector's monitor (fullscreen there)")->capture_default_str();
  cmd->add_option("--projector", o->size, "Projector resolution WxH; default: the monitor's mode (simulated: the preset's)");
  cmd->add_option("--mesh", o->mesh, "Surface mesh; default: the prototype face")->check(CLI::ExistingFile);
  cmd->add_option("--intrinsics", o->intrinsics,
                  "Projector intrinsics: an intrinsics file (calib intrinsics) or a calibration file (and its glass)");
  cmd->add_option("--fov", o->fov, "Vertical field of view guess, degrees, without --intrinsics")
      ->capture_default_str()->check(CLI::Range(5.0, 120.0));
  cmd->add_option("--model", o->model, "Glass model of the solve: apparent, exact, ignore")->capture_default_str();
  cmd->add_flag("--free-focal", o->free_focal, "Solve the focal length too");
  cmd->add_flag("--free-centre", o->free_centre, "Solve the principal point too");
  cmd->add_option("--latency-ms", o->latency_ms, "Wait after each pattern is on screen (display + projector)")
      ->capture_default_str()->check(CLI::Range(0, 5000));
  cmd->add_option("--discard", o->discard, "Camera frames dropped per pattern (buffered from before it changed)")
      ->capture_default_str()->check(CLI::Range(0, 30));
  cmd->add_option("--exposure", o->exposure, "Locked camera exposure (backend units)")->capture_default_str();
  cmd->add_option("--gain", o->gain, "Locked camera gain")->capture_default_str();
  cmd->add_option("--name", o->name, "Projector model name recorded in the file")->capture_default_str();
  cmd->add_option("--out", o->out, "Folder for calibration.json, warp.warp, residuals.png, coverage.png")->required();
  cmd->add_flag("--windowed", o->windowed, "A window of the projector's size instead of fullscreen");
  cmd->footer(
      "Esc during the capture cancels it (nothing is written). A capture graded low writes the pictures but not\n"
      "calibration.json (an earlier one is kept).\n"
      "Example: likeness calib capture --camera 0 --camera-model camera.json --monitor 1 --out rig/");
  cmd->callback([o] {
    if (o->camera_model.empty() && o->simulated.empty())
      throw Error("the camera's model is needed to know what it sees: give --camera-model FILE (or --simulated PRESET "
                  "for a simulated capture)");
    const calib::SimRenderer renderer = calib::parse_sim_renderer(o->renderer);  // bad input before the camera
    const calib::Surface surface = load_calib_surface(o->mesh);
    calib::CameraSettings cs;
    cs.device = o->camera;
    cs.exposure = o->exposure;
    cs.gain = o->gain;
    cs.projector_latency = std::chrono::milliseconds(o->latency_ms);
    cs.discard_frames = o->discard;
    calib::CameraCapture camera(cs);  // a missing camera fails here, before the display is asked anything
    std::printf("%s\n", camera.describe().c_str());
    const window::MonitorInfo monitor = monitor_at(o->monitor);
    calib::SolveOptions solve;
    solve.model = calib::parse_glass_model(o->model);
    solve.free_focal = o->free_focal;
    solve.free_centre = o->free_centre;

    // The camera's view of the surface, the projector's intrinsics and the glass.
    calib::SurfaceView camera_view;
    calib::Intrinsics in;
    calib::GlassFront glass;
    std::optional<calib::SimRig> rig;
    std::optional<calib::SimCapture> truth;
    int width = monitor.width, height = monitor.height;
    if (!o->simulated.empty()) {
      calib::SimSettings s = calib::SimSettings::preset(o->simulated);
      if (!o->size.empty()) parse_wxh(o->size, s.projector_width, s.projector_height, "--projector");
      width = s.projector_width;
      height = s.projector_height;
      rig = calib::make_sim_rig(s, surface);
      if (renderer == calib::SimRenderer::Engine) {
        engine::Context context;
        truth = calib::simulate_geometry_engine(context, *rig, surface);
      } else {
        truth = calib::simulate_geometry(*rig, surface);
      }
      camera_view = truth->camera_view;
      in = rig->projector.intrinsics;
      glass = rig->glass;
    } else {
      const calib::Calibration camera_file = calib::load_calibration(o->camera_model);
      calib::check_matches(camera_file, surface.hash, camera_file.output_width(), camera_file.output_height(),
                           o->camera_model);
      camera_view = calib::camera_view_of(surface, camera_file);  // calib camera-pose's file, or the simulator's
      glass = camera_file.glass;
      if (!o->size.empty()) parse_wxh(o->size, width, height, "--projector");
      in = ui::intrinsics_from_fov(width, height, o->fov);
    }
    if (!o->intrinsics.empty() && calib::is_intrinsics_file(read_file(o->intrinsics))) {
      in = calib::intrinsics_for_solve(calib::load_intrinsics_file(o->intrinsics), width, height, o->intrinsics);
    } else if (!o->intrinsics.empty()) {
      const calib::Calibration prior = calib::load_calibration(o->intrinsics);
      if (prior.output_width() != width || prior.output_height() != height)
        throw Error("'" + o->intrinsics + "' is for a " + std::to_string(prior.output_width()) + "x" +
                    std::to_string(prior.output_height()) + " projector, not " + std::to_string(width) + "x" +
                    std::to_string(height));
      in = prior.projector.intrinsics;
      if (rig) glass = prior.glass;
    }
    if (!o->windowed && rig && (width != monitor.width || height != monitor.height))
      std::fprintf(stderr, "likeness: note: the %dx%d patterns are shown scaled on the %dx%d monitor (simulated capture)\n",
                   width, height, monitor.width, monitor.height);
    else if (!o->windowed && (width != monitor.width || height != monitor.height))
      throw Error("the projector resolution " + std::to_string(width) + "x" + std::to_string(height) +
                  " is not monitor " + std::to_string(o->monitor) + "'s mode (" + std::to_string(monitor.width) + "x" +
                  std::to_string(monitor.height) + ")");

    const calib::GrayCode code(width, height);
    std::vector<cv::Mat> patterns;
    for (int i = 0; i < code.frame_count(); ++i) {
      cv::Mat rgba;
      cv::cvtColor(code.frame(i), rgba, cv::COLOR_GRAY2RGBA);
      patterns.push_back(rgba);
    }

    std::vector<cv::Mat> frames;
    const auto t0 = std::chrono::steady_clock::now();
    {
      ui::CanvasWindow window(projector_window(o->monitor, width, height, o->windowed, "likeness calib capture"));
      size_t shown = 0;
      frames = camera.capture(patterns, [&](const cv::Mat& pattern) {
        for (const ui::UiEvent& e : window.wait_events(0.0))
          if ((e.type == ui::UiEvent::Type::KeyDown && e.key == ui::Key::Escape) || e.type == ui::UiEvent::Type::Close)
            throw Error("capture cancelled at pattern " + std::to_string(shown + 1) + " of " +
                        std::to_string(patterns.size()) + "; nothing was written");
        if (!window.present_and_wait(pattern))
          throw Error("the projector window could not show pattern " + std::to_string(shown + 1));
        ++shown;
      });
    }
    const double capture_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("captured %zu frames (%dx%d patterns) in %.1f s\n", frames.size(), width, height, capture_s);

    const auto t1 = std::chrono::steady_clock::now();
    const ui::CaptureSolve r = ui::solve_capture(frames, code, camera_view, in, glass, solve);
    const double solve_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    std::printf("decode: %.1f%% of lit pixels valid; solve (%s): %zu correspondences, %d inliers, reprojection RMS %.3f px "
                "(%.2f s)\n",
                100 * r.decode_valid_share, o->model.c_str(), r.correspondences.size(), r.solve.inliers, r.solve.rms_px,
                solve_s);
    if (rig)
      std::printf("against the simulated truth: misregistration %.4f px\n",
                  calib::misregistration_px(*truth, rig->projector, r.solve.projector, rig->glass, solve.model));
    std::printf("quality: %s\n", r.quality.grade.c_str());
    for (const auto& reason : r.quality.reasons) std::printf("  - %s\n", reason.c_str());
    const calib::Calibration c = ui::capture_calibration(r, surface, glass, solve.model, o->name);
    const fs::path dir(o->out);
    if (!r.quality.good) {
      std::error_code ec;
      fs::create_directories(dir, ec);
      calib::save_picture(calib::coverage_map(frames[0], r.decode), dir / "coverage.png");
      throw Error("the capture is graded low (reasons above); " + (dir / "calibration.json").string() +
                  " was not written (coverage.png shows what decoded)");
    }
    ui::write_capture_outputs(r, c, surface, frames[0], dir);
    std::printf("wrote %s: calibration.json warp.warp residuals.png coverage.png\n", dir.string().c_str());
  });
}

}  // namespace likeness::cli
