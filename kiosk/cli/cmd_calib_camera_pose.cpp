// likeness calib camera-pose: the camera's model relative to the glass block from landmarks the
// installer clicked on one camera frame (calib/camera_pose.h), written as the calibration file
// `calib capture --camera-model` and `calib verify --camera-model` read.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "calib/camera_pose.h"
#include "calib/intrinsics_file.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {

void add_calib_camera_pose(CLI::App& calib_cmd) {
  struct Options {
    std::string image, points, intrinsics, glass, mesh, output, model = "exact", name = "camera";
    double focal_guess = 0, index = 0;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = calib_cmd.add_subcommand(
      "camera-pose", "Solve the camera's pose relative to the block (and its focal length and centre without "
                     "--intrinsics) from landmarks clicked on one of its frames; accept <= 1.0 px RMS");
  cmd->add_option("--image", o->image, "The camera frame the landmarks were clicked on (its size is checked)")
      ->required();
  cmd->add_option("--points", o->points,
                  "The clicks: a landmark file (likeness-landmarks 1: VERTEX X Y per line, camera pixels), as "
                  "calib manual and manual-window use")
      ->required();
  auto* in_opt = cmd->add_option("--intrinsics", o->intrinsics,
                                 "The camera's intrinsics: an intrinsics file (likeness-projector-intrinsics format) "
                                 "or a calibration file whose projector entry is this camera");
  auto* focal_opt = cmd->add_option("--focal-guess", o->focal_guess,
                                    "Without known intrinsics: a focal length guess in pixels; the focal length and "
                                    "the centre are solved too (needs 8 or more landmarks)");
  in_opt->excludes(focal_opt);
  cmd->add_option("--glass", o->glass, "Take the glass (front face, normal, index) from this calibration file");
  cmd->add_option("--index", o->index, "The glass's refractive index (default: the file's, or 1.52)")
      ->check(CLI::Range(1.0, 3.0));
  cmd->add_option("--mesh", o->mesh, "Surface mesh; default: the prototype face")->check(CLI::ExistingFile);
  cmd->add_option("--model", o->model,
                  "Glass model of the solve: exact (what capture and verify use), apparent, ignore")
      ->capture_default_str();
  cmd->add_option("--name", o->name, "Camera name recorded in the file")->capture_default_str();
  cmd->add_option("-o,--output", o->output, "camera.json to write (only when accepted)")->required();
  cmd->footer("Example: likeness calib camera-pose --image frame.png --points clicks.txt --intrinsics cam.intrinsics "
              "-o camera.json\n         likeness calib capture --camera 0 --camera-model camera.json --out rig/");
  cmd->callback([o] {
    if (o->intrinsics.empty() && !(o->focal_guess > 0))
      throw Error("the camera's focal length is needed: give --intrinsics FILE or --focal-guess PX");
    const cv::Mat frame = cv::imread(o->image, cv::IMREAD_UNCHANGED);
    if (frame.empty()) throw Error("cannot read the camera frame '" + o->image + "' (PNG, JPEG, TIFF or BMP)");
    const calib::Surface surface =
        calib::load_surface(o->mesh.empty() ? mesh::prototype_mesh_path() : std::filesystem::path(o->mesh));
    const auto clicks = calib::load_landmarks(o->points);
    calib::GlassFront glass;
    calib::Intrinsics in;
    calib::CameraPoseOptions po;
    po.model = calib::parse_glass_model(o->model);
    if (!o->intrinsics.empty() && calib::is_intrinsics_file(read_file(o->intrinsics))) {
      const calib::IntrinsicsFile file = calib::load_intrinsics_file(o->intrinsics);
      if (file.fit.intrinsics.width != frame.cols || file.fit.intrinsics.height != frame.rows)
        throw Error("'" + o->image + "' is " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                    " but the intrinsics '" + o->intrinsics + "' are for " + std::to_string(file.fit.intrinsics.width) +
                    "x" + std::to_string(file.fit.intrinsics.height) + ": give a frame at the intrinsics' resolution");
      in = calib::intrinsics_for_solve(file, frame.cols, frame.rows, o->intrinsics);
    } else if (!o->intrinsics.empty()) {
      const calib::Calibration prior = calib::load_calibration(o->intrinsics);
      in = prior.projector.intrinsics;
      glass = prior.glass;
    } else {
      in = calib::intrinsics_from_focal(frame.cols, frame.rows, o->focal_guess);
      po.free_focal = po.free_centre = true;
    }
    if (!o->glass.empty()) glass = calib::load_calibration(o->glass).glass;
    if (o->index > 0) glass.index = o->index;
    const calib::CameraPoseSolve r = [&] {
      try {
        return calib::solve_camera_pose(surface, clicks, frame.cols, frame.rows, in, glass, po);
      } catch (const Error& e) {
        throw Error(o->points + ": " + e.what() + "; " + o->output + " was not written");
      }
    }();
    for (size_t i = 0; i < clicks.size(); ++i)
      std::printf("landmark %3u: residual %.2f px\n", clicks[i].vertex, r.solve.residual_px[i]);
    const calib::Device& cam = r.solve.projector;
    const calib::Vec3 c = cam.pose.centre();
    std::printf("RMS %.3f px over %zu landmarks, focal %.1f x %.1f px, centre (%.1f, %.1f), camera at (%.1f, %.1f, %.1f) mm\n",
                r.solve.rms_px, clicks.size(), cam.intrinsics.fx, cam.intrinsics.fy, cam.intrinsics.cx,
                cam.intrinsics.cy, c.x(), c.y(), c.z());
    calib::save_calibration(calib::camera_calibration(surface, r, glass, o->name), o->output);
    std::printf("accepted; wrote %s (give it as --camera-model)\n", o->output.c_str());
  });
}

}  // namespace likeness::cli
