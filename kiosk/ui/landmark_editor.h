#pragma once
// The logic of `likeness calib manual-window`: the projector's whole output is this view. It
// shows the engraved surface's wireframe as the current estimate projects it, and the
// landmarks (calib::prototype_landmark_vertices()) as crosses the installer drags onto the
// physical face; calib::LandmarkSession re-solves the pose after every edit. No window here:
// events in (ui::UiEvent, projector pixels), a picture out (draw()).
//
// Mouse: drag a cross (Shift held: the cross moves at 1/4 of the pointer's speed, for the last
// fraction of a pixel). Keys: arrows nudge the selected landmark 1 px (Shift: 0.25 px), n snaps
// it to where the current solve projects its vertex, Tab / Shift+Tab select the next / previous
// landmark, z or Ctrl+Z undo, Enter accept (refused above the RMS limit, the reason on screen;
// accepted: the calibration file is written like `calib manual` writes it), Esc quit without
// writing.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "calib/calibration_file.h"
#include "calib/manual_solve.h"
#include "calib/surface.h"
#include "kiosk/ui/ui_event.h"

namespace likeness::ui {

// A first pose for the projector before any landmark is placed: on the block's normal through
// the face's centre, far enough that the face fills about half of the image height.
calib::Pose initial_projector_pose(const calib::Surface& surface, const calib::Intrinsics& intrinsics);

// Intrinsics of a projector of the given output size from a vertical field of view (centre in
// the middle), as `calib manual` guesses them.
calib::Intrinsics intrinsics_from_fov(int width, int height, double fov_deg);

class LandmarkEditor {
 public:
  enum class Command { None, Quit, Accepted };
  static constexpr double kPickRadius = 14.0;  // projector pixels around a cross that grab it
  static constexpr double kSlowDrag = 0.25;    // cross speed per pointer speed with Shift held

  // The landmarks start where `initial_pose` projects them unless `landmarks` is given (e.g. a
  // landmark file to carry on from). The surface must outlive the editor.
  LandmarkEditor(const calib::Surface& surface, const calib::Intrinsics& intrinsics, const calib::GlassFront& glass,
                 const calib::ManualOptions& options, const calib::Pose& initial_pose, std::filesystem::path output,
                 std::string projector_name = "projector", std::vector<calib::Landmark> landmarks = {});

  Command handle(const UiEvent& event);

  int pick(const calib::Vec2& projector_xy) const;  // landmark index, or -1
  void select(int index);
  int selected() const { return selected_; }
  void nudge(const calib::Vec2& delta);  // the selected landmark
  void snap();                           // the selected landmark
  bool undo();                           // false: back at the start
  // Writes the calibration when the solve is acceptable; otherwise message() says why.
  bool accept();

  const calib::LandmarkSession& session() const { return session_; }
  // The projector as currently estimated: the last solve, or the initial pose before one.
  calib::Device estimate() const;
  // Where a landmark is drawn: its placed position, or mid-drag where the drag has taken it.
  calib::Vec2 shown_position(int index) const;
  const std::string& message() const { return message_; }

  // The projector's image (CV_8UC4 RGBA, the intrinsics' size): black, the wireframe, the
  // crosses with their residuals, the RMS and the state in a corner.
  cv::Mat draw() const;

  // The camera mode (`calib manual-window --camera-image`, for `calib camera-pose`'s clicks): the
  // camera frame (CV_8UC4 RGBA, the intrinsics' size) drawn under the wireframe instead of black;
  // the landmarks and the estimate are then the camera's. Throws likeness::Error for another size.
  void set_background(const cv::Mat& rgba);

 private:
  void finish_drag();
  // The wireframe as `device` projects it, cached until the estimate changes.
  const cv::Mat& wireframe(const calib::Device& device) const;

  const calib::Surface& surface_;
  calib::Intrinsics intrinsics_;
  calib::GlassFront glass_;
  calib::ManualOptions options_;
  calib::Pose initial_pose_;
  std::filesystem::path output_;
  std::string projector_name_;
  calib::LandmarkSession session_;
  size_t user_edits_ = 0;  // undo stops at the landmarks the editor started with

  int selected_ = -1;
  bool dragging_ = false;
  bool drag_moved_ = false;
  calib::Vec2 drag_position_ = calib::Vec2::Zero();
  calib::Vec2 last_pointer_ = calib::Vec2::Zero();
  std::string message_;
  cv::Mat background_;  // empty: black (the projector's own output)
  mutable cv::Mat wire_;
  mutable calib::Device wire_device_;
};

}  // namespace likeness::ui
