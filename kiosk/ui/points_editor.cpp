#include "kiosk/ui/points_editor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "avatar/photo/face_fit.h"
#include "kiosk/ui/overlay_drawing.h"

namespace likeness::ui {
namespace {

// Feature rows by group (avatar/photo/feature_points.h's order), each drawn in its own colour
// so that a point dragged onto the wrong feature stands out. BGR.
cv::Scalar group_colour(int index) {
  if (index < 9) return {80, 200, 255};    // jaw: orange
  if (index < 15) return {255, 200, 80};   // brows: light blue
  if (index < 23) return {80, 255, 80};    // eyes: green
  if (index < 28) return {255, 120, 255};  // nose: magenta
  return {80, 80, 255};                    // mouth: red
}

// Status text over the photo: outlined, so it reads over any photo.
void put_text(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour, double size = 0.45) {
  put_label(image, text, at, colour, size, true);
}

}  // namespace

PointsEditor::PointsEditor(cv::Mat photo_bgr, const photo::FeaturePoints& points, mesh::Mesh prototype,
                           std::filesystem::path output)
    : photo_(std::move(photo_bgr)), prototype_(std::move(prototype)), output_(std::move(output)), points_(points) {
  if (photo_.empty() || photo_.type() != CV_8UC3) throw Error("the points editor needs an 8-bit colour photo");
  if (points_.image_width != uint32_t(photo_.cols) || points_.image_height != uint32_t(photo_.rows))
    throw Error("the points are for a " + std::to_string(points_.image_width) + "x" +
                std::to_string(points_.image_height) + " image but the photo is " + std::to_string(photo_.cols) + "x" +
                std::to_string(photo_.rows));
  photo::validate_feature_points(points_, "points");
  if (prototype_.vertex_count() != 468) throw Error("the points editor needs the 468-vertex prototype face");
  prototype_xy_.resize(Eigen::Index(prototype_.vertex_count()), 2);
  for (size_t v = 0; v < prototype_.vertex_count(); ++v)
    prototype_xy_.row(Eigen::Index(v)) << double(prototype_.positions[v].x), double(prototype_.positions[v].y);
  std::set<std::pair<uint32_t, uint32_t>> unique;
  for (const auto& t : prototype_.triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      unique.insert({std::min(a, b), std::max(a, b)});
    }
  edges_.assign(unique.begin(), unique.end());
  mesh_xy_ = Eigen::MatrixX2d::Zero(prototype_xy_.rows(), 2);
  refit();
  set_view_size(photo_.cols, photo_.rows);
}

void PointsEditor::set_view_size(int width, int height) {
  view_width_ = std::max(width, 1);
  view_height_ = std::max(height, 1);
  view_ = PhotoView::fit(photo_.cols, photo_.rows, view_width_, view_height_);
}

void PointsEditor::refit() {
  try {
    const photo::PrototypeWarp warp(prototype_, points_);
    Eigen::MatrixX2d xy(prototype_xy_.rows(), 2);
    for (Eigen::Index v = 0; v < prototype_xy_.rows(); ++v) xy.row(v) = warp.to_photo(prototype_xy_.row(v));
    mesh_xy_ = std::move(xy);
    fit_error_.clear();
    ++fits_;
  } catch (const Error& e) {
    // Mid-edit the points may be degenerate (a point dragged onto another, the eyes swapped):
    // the last fit stays on screen and the status line says why this one failed.
    fit_error_ = e.what();
  }
}

void PointsEditor::push_history() { history_.push_back(points_.xy); }

int PointsEditor::pick(cv::Point2d view_xy) const {
  int best = -1;
  double best_d = kPickRadius;
  for (int i = 0; i < photo::kFeatureCount; ++i) {
    const cv::Point2d p = view_.to_view({points_.xy(i, 0), points_.xy(i, 1)});
    const double d = std::hypot(p.x - view_xy.x, p.y - view_xy.y);
    if (d <= best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

void PointsEditor::select(int index) { selected_ = (index >= 0 && index < photo::kFeatureCount) ? index : -1; }

void PointsEditor::move_point(int index, Eigen::RowVector2d photo_xy) {
  if (index < 0 || index >= photo::kFeatureCount) return;
  push_history();
  // The points file requires every point inside the image (validate_feature_points).
  photo_xy.x() = std::clamp(photo_xy.x(), 0.0, double(photo_.cols));
  photo_xy.y() = std::clamp(photo_xy.y(), 0.0, double(photo_.rows));
  points_.xy.row(index) = photo_xy;
  modified_ = true;
  refit();
}

void PointsEditor::nudge(double dx, double dy) {
  if (selected_ < 0) return;
  move_point(selected_, points_.xy.row(selected_) + Eigen::RowVector2d(dx, dy));
}

bool PointsEditor::undo() {
  if (history_.empty()) return false;
  points_.xy = history_.back();
  history_.pop_back();
  modified_ = true;
  refit();
  return true;
}

bool PointsEditor::save() {
  if (!fit_error_.empty()) {
    message_ = "not saved: " + fit_error_;
    return false;
  }
  photo::FeaturePoints out = points_;
  out.source = "manual";
  try {
    photo::save_points_json(out, output_);
  } catch (const Error& e) {
    message_ = std::string("not saved: ") + e.what();
    return false;
  }
  modified_ = false;
  message_ = "saved " + output_.string();
  return true;
}

void PointsEditor::drag_to(cv::Point2d view_xy) {
  const cv::Point2d p = view_.to_photo(view_xy) + grab_offset_;
  // A drag is one undo step: its first movement records the points before it, later
  // movements replace the point without growing the history.
  Eigen::RowVector2d xy(std::clamp(p.x, 0.0, double(photo_.cols)), std::clamp(p.y, 0.0, double(photo_.rows)));
  if (!drag_moved_) {
    push_history();
    drag_moved_ = true;
  }
  points_.xy.row(selected_) = xy;
  modified_ = true;
  refit();
}

PointsEditor::Command PointsEditor::handle(const UiEvent& e) {
  switch (e.type) {
    case UiEvent::Type::MouseDown: {
      if (e.button != 0) break;
      const int hit = pick({e.x, e.y});
      select(hit);
      dragging_ = hit >= 0;
      drag_moved_ = false;
      if (dragging_) {
        const cv::Point2d at = view_.to_photo({e.x, e.y});
        grab_offset_ = cv::Point2d(points_.xy(hit, 0), points_.xy(hit, 1)) - at;
      }
      break;
    }
    case UiEvent::Type::MouseMove:
      if (dragging_) drag_to({e.x, e.y});
      break;
    case UiEvent::Type::MouseUp:
      // The last move already put the point there; a click without a move edits nothing.
      if (e.button == 0) dragging_ = false;
      break;
    case UiEvent::Type::KeyDown: {
      const double step = (e.mods & kShift) ? 0.25 : 1.0;
      switch (e.key) {
        case Key::Escape: return Command::Quit;
        case Key::S:
        case Key::Enter:
          if (!e.repeat) save();
          break;
        case Key::Z: undo(); break;
        case Key::Left: nudge(-step, 0); break;
        case Key::Right: nudge(step, 0); break;
        case Key::Up: nudge(0, -step); break;
        case Key::Down: nudge(0, step); break;
        case Key::Tab: {
          const int n = photo::kFeatureCount;
          const int from = selected_ < 0 ? ((e.mods & kShift) ? 0 : n - 1) : selected_;
          select((e.mods & kShift) ? (from + n - 1) % n : (from + 1) % n);
          break;
        }
        default: break;
      }
      break;
    }
    case UiEvent::Type::Resized: break;
    case UiEvent::Type::Close: return Command::Quit;
  }
  return Command::None;
}

cv::Mat PointsEditor::draw() const {
  cv::Mat view(view_height_, view_width_, CV_8UC3, cv::Scalar(40, 40, 40));
  const cv::Point2d tl = view_.to_view({0, 0});
  const cv::Point2d br = view_.to_view({double(photo_.cols), double(photo_.rows)});
  const cv::Rect rect(to_pixel(tl), to_pixel(br));
  const cv::Rect inside = rect & cv::Rect(0, 0, view_width_, view_height_);
  if (inside.area() > 0) {
    if (scaled_for_ != view_.scale || scaled_photo_.size() != rect.size()) {
      // Area averaging when shrinking (no aliasing of fine detail), linear when enlarging.
      cv::resize(photo_, scaled_photo_, rect.size(), 0, 0, view_.scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
      scaled_for_ = view_.scale;
    }
    scaled_photo_(inside - rect.tl()).copyTo(view(inside));
  }

  // Wireframe at half opacity: the face under it must stay visible to judge the fit. Drawn and
  // blended only inside the mesh's bounding box (a whole-view blend cost more than the lines).
  std::vector<cv::Point> px(size_t(mesh_xy_.rows()));
  for (Eigen::Index v = 0; v < mesh_xy_.rows(); ++v)
    px[size_t(v)] = to_pixel(view_.to_view({mesh_xy_(v, 0), mesh_xy_(v, 1)}));
  const cv::Rect box = (cv::boundingRect(px) + cv::Size(3, 3) - cv::Point(1, 1)) & cv::Rect(0, 0, view_width_, view_height_);
  if (box.area() > 0) {
    cv::Mat under = view(box);
    cv::Mat lines = under.clone();
    const cv::Scalar wire = fit_error_.empty() ? cv::Scalar(255, 255, 120) : cv::Scalar(120, 120, 255);
    for (const auto& [a, b] : edges_)
      cv::line(lines, px[a] - box.tl(), px[b] - box.tl(), wire, 1, cv::LINE_AA);
    cv::addWeighted(lines, 0.5, under, 0.5, 0.0, under);
  }

  for (int i = 0; i < photo::kFeatureCount; ++i) {
    const cv::Point c = to_pixel(view_.to_view({points_.xy(i, 0), points_.xy(i, 1)}));
    cv::circle(view, c, 4, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);
    cv::circle(view, c, 3, group_colour(i), cv::FILLED, cv::LINE_AA);
    if (i == selected_) draw_selection_ring(view, c, 8, cv::Scalar(0, 255, 255));
  }

  // Status lines: the selection, then what happened last, then the keys.
  char line[256];
  if (selected_ >= 0)
    std::snprintf(line, sizeof line, "%s  (%.2f, %.2f)%s", photo::feature_definitions()[size_t(selected_)].name,
                  points_.xy(selected_, 0), points_.xy(selected_, 1), modified_ ? "  [modified]" : "");
  else
    std::snprintf(line, sizeof line, "click a point to select it%s", modified_ ? "  [modified]" : "");
  put_text(view, line, {8, 18}, cv::Scalar(255, 255, 255));
  if (!fit_error_.empty())
    put_text(view, "no fit: " + fit_error_, {8, 38}, cv::Scalar(80, 80, 255));
  else if (!message_.empty())
    put_text(view, message_, {8, 38}, cv::Scalar(160, 255, 160));
  put_text(view, "drag points | arrows nudge (Shift 0.25 px) | Tab next | z undo | s/Enter save | Esc quit",
           {8, view_height_ - 8}, cv::Scalar(220, 220, 220), 0.4);

  cv::Mat rgba;
  cv::cvtColor(view, rgba, cv::COLOR_BGR2RGBA);
  return rgba;
}

}  // namespace likeness::ui
