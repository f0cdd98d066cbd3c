#pragma once
// The logic of `likeness points`: the 38 feature points of a photograph (avatar/photo/
// feature_points.h), edited with the mouse and keys, the prototype fitted to them (the same
// thin-plate warp `likeness build` uses, avatar/photo/face_fit.h) after every change so the
// user sees the mesh follow, undo, and saving to the points file `likeness build --points` reads.
// No window here: events go in (ui::UiEvent, view pixels), a picture comes out (draw()); the
// window around it is a thin loop (kiosk/cli/cmd_points.cpp).
//
// Keys: s or Enter save (atomic; refused while the points give no fit), z or Ctrl+Z undo, arrows
// nudge the selected point 1 px (Shift: 0.25 px), Tab / Shift+Tab select the next / previous
// point, Esc quit (asks nothing: unsaved edits are lost, the file on disk stays as it was).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "avatar/mesh/mesh.h"
#include "avatar/photo/feature_points.h"
#include "kiosk/ui/photo_view.h"
#include "kiosk/ui/ui_event.h"

namespace likeness::ui {

class PointsEditor {
 public:
  enum class Command { None, Quit };
  using PointsXY = Eigen::Matrix<double, photo::kFeatureCount, 2>;

  static constexpr double kPickRadius = 12.0;  // view pixels around a point that grab it

  // `photo_bgr`: CV_8UC3, the photo as `likeness build` loads it (its size must be the points'
  // image size: likeness::Error otherwise). `prototype`: the 468-vertex canonical face.
  // `output`: where s / Enter saves.
  PointsEditor(cv::Mat photo_bgr, const photo::FeaturePoints& points, mesh::Mesh prototype,
               std::filesystem::path output);

  // The view the photo is shown in (view pixels); events are in the same pixels.
  void set_view_size(int width, int height);
  const PhotoView& view() const { return view_; }

  // One window event. Returns Quit for Esc and a window close.
  Command handle(const UiEvent& event);

  // The edits behind the events (photo pixels), each one step of undo.
  int pick(cv::Point2d view_xy) const;  // nearest point within kPickRadius, or -1
  void select(int index);               // -1: none
  int selected() const { return selected_; }
  void move_point(int index, Eigen::RowVector2d photo_xy);  // clamped into the image
  void nudge(double dx, double dy);                          // the selected point
  bool undo();                                               // false: nothing to undo
  size_t undo_depth() const { return history_.size(); }

  // Saves the points (source "manual") atomically to the output path. Returns false, with
  // message() saying why, when the points give no fit or the file cannot be written.
  bool save();

  const photo::FeaturePoints& points() const { return points_; }
  bool modified() const { return modified_; }
  // The fitted prototype's vertices in photo pixels (468 x 2), from the last points that fit.
  const Eigen::MatrixX2d& mesh_xy() const { return mesh_xy_; }
  // Why the current points give no fit (empty when they do); the mesh shown is then the last fit.
  const std::string& fit_error() const { return fit_error_; }
  uint64_t fits() const { return fits_; }  // successful refits so far
  const std::string& message() const { return message_; }  // the last save's outcome, for the status line

  // The view as RGBA (CV_8UC4, the view size): photo, translucent wireframe, points, status line.
  cv::Mat draw() const;

 private:
  void push_history();
  void refit();
  void drag_to(cv::Point2d view_xy);

  cv::Mat photo_;
  mesh::Mesh prototype_;
  Eigen::MatrixX2d prototype_xy_;                     // 468 x 2, the warp's domain
  std::vector<std::pair<uint32_t, uint32_t>> edges_;  // the wireframe, each edge once
  std::filesystem::path output_;
  photo::FeaturePoints points_;
  std::vector<PointsXY> history_;
  PhotoView view_;
  int view_width_ = 0, view_height_ = 0;
  mutable cv::Mat scaled_photo_;  // the photo at the view's scale, cached per view size
  mutable double scaled_for_ = 0;

  int selected_ = -1;
  bool dragging_ = false;
  bool drag_moved_ = false;
  cv::Point2d grab_offset_;  // photo pixels from the pointer to the point, kept while dragging

  Eigen::MatrixX2d mesh_xy_;
  std::string fit_error_;
  uint64_t fits_ = 0;
  bool modified_ = false;
  std::string message_;
};

}  // namespace likeness::ui
