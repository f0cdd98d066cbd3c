// likeness points: the interactive feature-point editor (kiosk/ui/points_editor.h) in a window.
// Everything that can fail on bad input (photo, points file, prototype) is checked before the
// window opens, so a typo never flashes a window up.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "avatar/capture/shape_model.h"
#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/feature_points.h"
#include "avatar/photo/photo_file.h"
#include "kiosk/cli/commands.h"
#include "kiosk/ui/canvas_window.h"
#include "kiosk/ui/points_editor.h"

namespace likeness::cli {

void add_points_command(CLI::App& app) {
  struct Options {
    std::string photo, points, output, shape_model = capture::kDefaultShapeModelPath;
    double scale = 0;
    uint32_t monitor = 0;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("points", "Edit the 38 feature points of a photo in a window, with the fitted mesh shown live");
  cmd->add_option("photo", o->photo, "Photograph (PNG, JPEG, ...)")->required();
  cmd->add_option("--points", o->points, "Start from these points (likeness-points JSON); default: detect them (dlib)");
  cmd->add_option("-o,--output", o->output, "Points file to write on s / Enter (likeness-points JSON)")->required();
  cmd->add_option("--shape-model", o->shape_model, "dlib 68-point shape predictor (when detecting)")->capture_default_str();
  cmd->add_option("--scale", o->scale, "Window pixels per photo pixel; default: the photo fitted to the monitor")
      ->check(CLI::Range(0.05, 8.0));
  cmd->add_option("--monitor", o->monitor, "Monitor to open the window on (0: primary)")->capture_default_str();
  cmd->footer(
      "Mouse: drag a point. Keys: arrows nudge the selected point 1 px (Shift: 0.25 px), Tab / Shift+Tab next /\n"
      "previous point, z or Ctrl+Z undo, s or Enter save (atomic), Esc quit without asking (unsaved edits are\n"
      "lost; the file on disk is untouched).\n"
      "Example: likeness points photo.jpg --points me.avatar/points.json -o fixed.json\n"
      "         likeness build photo.jpg --points fixed.json -o me.avatar");
  cmd->callback([o] {
    const photo::Photo photo = photo::load_photo(o->photo);
    for (const std::string& w : photo.warnings) std::fprintf(stderr, "likeness: warning: %s\n", w.c_str());
    photo::FeaturePoints points;
    if (!o->points.empty()) {
      points = photo::load_points_json(o->points);
      if (points.image_width != uint32_t(photo.bgr.cols) || points.image_height != uint32_t(photo.bgr.rows))
        throw Error("'" + o->points + "' is for a " + std::to_string(points.image_width) + "x" +
                    std::to_string(points.image_height) + " image but '" + o->photo + "' is " +
                    std::to_string(photo.bgr.cols) + "x" + std::to_string(photo.bgr.rows));
    } else {
      const auto model = capture::ShapeModel::load(o->shape_model);
      photo::BuildReport report;
      points = photo::detect_feature_points(photo, *model, o->photo, report);
      for (const std::string& w : report.warnings) std::fprintf(stderr, "likeness: warning: %s\n", w.c_str());
    }
    ui::PointsEditor editor(photo.bgr, points, mesh::load_mesh(mesh::prototype_mesh_path()), o->output);

    double scale = o->scale;
    if (scale <= 0) {
      const auto monitors = window::list_monitors();
      if (o->monitor >= monitors.size())
        throw Error("monitor " + std::to_string(o->monitor) + " does not exist (" + std::to_string(monitors.size()) +
                    " connected)");
      scale = ui::window_scale_for(photo.bgr.cols, photo.bgr.rows, monitors[o->monitor].width,
                                   monitors[o->monitor].height);
    }
    window::WindowOptions wo;
    wo.width = uint32_t(std::max(1L, std::lround(photo.bgr.cols * scale)));
    wo.height = uint32_t(std::max(1L, std::lround(photo.bgr.rows * scale)));
    wo.title = "likeness points: " + std::filesystem::path(o->photo).filename().string();
    wo.monitor = o->monitor;
    ui::CanvasWindow window(wo);

    bool dirty = true, announced = false, quit = false;
    while (!quit) {
      // Nothing to draw: sleep until input arrives (the window is idle most of the time).
      const std::vector<ui::UiEvent> events = window.wait_events(dirty ? 0.0 : 0.5);
      for (size_t i = 0; i < events.size(); ++i) {
        const ui::UiEvent& e = events[i];
        // A drag follows the pointer's absolute position, so of several moves in a row only the
        // last matters: each refits the mesh (under a millisecond optimised, 30 ms in a debug build).
        if (e.type == ui::UiEvent::Type::MouseMove && i + 1 < events.size() &&
            events[i + 1].type == ui::UiEvent::Type::MouseMove)
          continue;
        if (e.type == ui::UiEvent::Type::Resized) {
          const VkExtent2D size = window.size();
          editor.set_view_size(int(size.width), int(size.height));
        } else if (editor.handle(e) == ui::PointsEditor::Command::Quit) {
          quit = true;
          break;
        } else if (e.type == ui::UiEvent::Type::KeyDown && (e.key == ui::Key::S || e.key == ui::Key::Enter) &&
                   !e.repeat) {
          // The outcome of each save, for the terminal (and scripts) as well as the window.
          std::printf("%s\n", editor.message().c_str());
          std::fflush(stdout);
        }
        dirty = true;
      }
      if (quit) break;
      const VkExtent2D size = window.size();
      if (dirty && size.width > 0 && size.height > 0 && window.present(editor.draw())) {
        dirty = false;
        if (!announced) {
          // Scripts (and the window test) wait for this line before sending input.
          std::printf("window ready: %ux%u, %s\n", size.width, size.height, window.device_name().c_str());
          std::fflush(stdout);
          announced = true;
        }
      }
    }
    if (editor.modified())
      std::fprintf(stderr, "likeness: quit with unsaved edits; %s is as it was\n", o->output.c_str());
  });
}

}  // namespace likeness::cli
