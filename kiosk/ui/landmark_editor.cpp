#include "kiosk/ui/landmark_editor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"
#include "calib/refraction.h"
#include "kiosk/ui/overlay_drawing.h"

namespace likeness::ui {
namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Point to_pixel(const calib::Vec2& p) { return ui::to_pixel(p.x(), p.y()); }

// Text on the projector's dark image: no outline needed.
void put_text(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour, double size = 0.55) {
  put_label(image, text, at, colour, size, false);
}

// Residual colours (RGBA): green within half the accept limit, yellow within it, red above.
cv::Scalar residual_colour(double residual, double limit) {
  if (residual <= 0.5 * limit) return {80, 255, 80, 255};
  if (residual <= limit) return {255, 230, 0, 255};
  return {255, 60, 60, 255};
}

}  // namespace

calib::Intrinsics intrinsics_from_fov(int width, int height, double fov_deg) {
  calib::Intrinsics in;
  in.width = width;
  in.height = height;
  in.fx = in.fy = 0.5 * height / std::tan(0.5 * fov_deg * kPi / 180.0);
  in.cx = 0.5 * width - 0.5;
  in.cy = 0.5 * height - 0.5;
  return in;
}

calib::Pose initial_projector_pose(const calib::Surface& surface, const calib::Intrinsics& intrinsics) {
  if (surface.positions.empty()) throw Error("the surface has no vertices");
  calib::Vec3 lo = surface.positions[0], hi = lo;
  for (const auto& p : surface.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const calib::Vec3 centre = 0.5 * (lo + hi);
  // Face height over half the image height at focal length fy: distance = fy * h / (H / 2).
  const double face_height = std::max(hi.y() - lo.y(), 1.0);
  const double distance = intrinsics.fy * face_height / (0.5 * intrinsics.height);
  const calib::Vec3 eye(centre.x(), centre.y(), std::max(hi.z(), 0.0) + distance);
  return calib::Pose::look_at(eye, centre, calib::Vec3::UnitY());
}

LandmarkEditor::LandmarkEditor(const calib::Surface& surface, const calib::Intrinsics& intrinsics,
                               const calib::GlassFront& glass, const calib::ManualOptions& options,
                               const calib::Pose& initial_pose, std::filesystem::path output, std::string projector_name,
                               std::vector<calib::Landmark> landmarks)
    : surface_(surface),
      intrinsics_(intrinsics),
      glass_(glass),
      options_(options),
      initial_pose_(initial_pose),
      output_(std::move(output)),
      projector_name_(std::move(projector_name)),
      session_(surface, intrinsics, glass, options) {
  if (intrinsics_.width < 16 || intrinsics_.height < 16) throw Error("the projector output is too small");
  if (landmarks.empty()) {
    const calib::Device guess{intrinsics_, initial_pose_};
    for (uint32_t v : calib::prototype_landmark_vertices()) {
      if (v >= surface_.vertex_count()) continue;  // another mesh: only the landmarks it has
      calib::Vec2 p;
      if (calib::project_with_model(guess, glass_, options_.model, surface_.positions[v], p) &&
          intrinsics_.contains(p))
        landmarks.push_back({v, p});
    }
  }
  for (const auto& l : landmarks) session_.place(l.vertex, l.projector);
  if (session_.landmarks().empty()) throw Error("no landmark of the surface lands inside the projector's image");
}

calib::Device LandmarkEditor::estimate() const {
  if (session_.solve()) return session_.solve()->projector;
  return {intrinsics_, initial_pose_};
}

calib::Vec2 LandmarkEditor::shown_position(int index) const {
  if (dragging_ && drag_moved_ && index == selected_) return drag_position_;
  return session_.landmarks()[size_t(index)].projector;
}

int LandmarkEditor::pick(const calib::Vec2& xy) const {
  int best = -1;
  double best_d = kPickRadius;
  for (size_t i = 0; i < session_.landmarks().size(); ++i) {
    const double d = (session_.landmarks()[i].projector - xy).norm();
    if (d <= best_d) {
      best_d = d;
      best = int(i);
    }
  }
  return best;
}

void LandmarkEditor::select(int index) {
  selected_ = (index >= 0 && size_t(index) < session_.landmarks().size()) ? index : -1;
}

void LandmarkEditor::nudge(const calib::Vec2& delta) {
  if (selected_ < 0) return;
  message_.clear();  // an edit makes an earlier refusal's reason stale
  session_.nudge(session_.landmarks()[size_t(selected_)].vertex, delta);
  ++user_edits_;
}

void LandmarkEditor::snap() {
  if (selected_ < 0) return;
  message_.clear();
  try {
    session_.snap(session_.landmarks()[size_t(selected_)].vertex);
    ++user_edits_;
  } catch (const Error& e) {
    message_ = std::string("cannot snap: ") + e.what();
  }
}

bool LandmarkEditor::undo() {
  if (user_edits_ == 0) return false;
  message_.clear();
  session_.undo();
  --user_edits_;
  return true;
}

void LandmarkEditor::finish_drag() {
  if (dragging_ && drag_moved_) {
    message_.clear();
    // The whole drag is one edit (one undo step, one re-solve) at the cross's final position.
    session_.place(session_.landmarks()[size_t(selected_)].vertex, drag_position_);
    ++user_edits_;
  }
  dragging_ = false;
  drag_moved_ = false;
}

bool LandmarkEditor::accept() {
  const auto& solve = session_.solve();
  if (!session_.last_error().empty() || !solve) {
    message_ = "not accepted: " + (session_.last_error().empty() ? std::string("no solve yet") : session_.last_error());
    return false;
  }
  if (!solve->acceptable) {
    message_ = "not accepted: " + solve->reason;
    return false;
  }
  calib::Calibration c;
  c.projector_name = projector_name_;
  c.projector = solve->projector;
  c.glass = glass_;
  c.model = options_.model;
  c.surface_hash = surface_.hash;
  c.surface_source = surface_.source;
  c.block_size = surface_.block_size;
  for (const auto& l : session_.landmarks())
    c.correspondences.push_back({calib::Vec2::Zero(), l.projector, surface_.positions[l.vertex]});
  const int n = int(session_.landmarks().size());
  c.stats = {"manual", solve->rms_px, n, n, 0.0, "good", {}};
  try {
    calib::save_calibration(c, output_);
  } catch (const Error& e) {
    message_ = std::string("not written: ") + e.what();
    return false;
  }
  char text[160];
  std::snprintf(text, sizeof text, "accepted: RMS %.3f px; wrote ", solve->rms_px);
  message_ = text + output_.string();
  return true;
}

LandmarkEditor::Command LandmarkEditor::handle(const UiEvent& e) {
  const calib::Vec2 pointer(e.x, e.y);
  switch (e.type) {
    case UiEvent::Type::MouseDown:
      if (e.button != 0) break;
      select(pick(pointer));
      dragging_ = selected_ >= 0;
      drag_moved_ = false;
      if (dragging_) drag_position_ = session_.landmarks()[size_t(selected_)].projector;
      last_pointer_ = pointer;
      break;
    case UiEvent::Type::MouseMove:
      if (dragging_) {
        // Relative: the cross moves by the pointer's motion, at a quarter of it while Shift is
        // held, so it can be placed finer than the pointer's pixel.
        const double gain = (e.mods & kShift) ? kSlowDrag : 1.0;
        drag_position_ += gain * (pointer - last_pointer_);
        drag_moved_ = drag_moved_ || (pointer - last_pointer_).squaredNorm() > 0;
      }
      last_pointer_ = pointer;
      break;
    case UiEvent::Type::MouseUp:
      if (e.button == 0) finish_drag();
      break;
    case UiEvent::Type::KeyDown: {
      const double step = (e.mods & kShift) ? 0.25 : 1.0;
      switch (e.key) {
        case Key::Escape: return Command::Quit;
        case Key::Enter:
          if (!e.repeat && accept()) return Command::Accepted;
          break;
        case Key::Z: undo(); break;
        case Key::N: snap(); break;
        case Key::Left: nudge({-step, 0}); break;
        case Key::Right: nudge({step, 0}); break;
        case Key::Up: nudge({0, -step}); break;
        case Key::Down: nudge({0, step}); break;
        case Key::Tab: {
          const int n = int(session_.landmarks().size());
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

const cv::Mat& LandmarkEditor::wireframe(const calib::Device& device) const {
  const bool same = wire_.cols == intrinsics_.width && wire_.rows == intrinsics_.height &&
                    wire_device_.pose.rotation == device.pose.rotation &&
                    wire_device_.pose.translation == device.pose.translation &&
                    wire_device_.intrinsics.fx == device.intrinsics.fx && wire_device_.intrinsics.fy == device.intrinsics.fy &&
                    wire_device_.intrinsics.cx == device.intrinsics.cx && wire_device_.intrinsics.cy == device.intrinsics.cy &&
                    wire_device_.intrinsics.distortion == device.intrinsics.distortion;
  if (same) return wire_;
  // Redrawn only when the estimate changes (an edit's re-solve); a drag only moves a cross.
  wire_ = background_.empty() ? cv::Mat(intrinsics_.height, intrinsics_.width, CV_8UC4, cv::Scalar(0, 0, 0, 255))
                              : background_.clone();
  std::vector<cv::Point2f> px(surface_.vertex_count());
  std::vector<char> ok(surface_.vertex_count());
  for (size_t v = 0; v < surface_.vertex_count(); ++v) {
    calib::Vec2 p;
    ok[v] = calib::project_with_model(device, glass_, options_.model, surface_.positions[v], p) ? 1 : 0;
    px[v] = cv::Point2f(float(p.x()), float(p.y()));
  }
  // Dim grey: bright enough to line up with the engraving, dim enough not to hide the crosses.
  for (const auto& t : surface_.triangles)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = t[size_t(e)], b = t[size_t((e + 1) % 3)];
      if (a < b && ok[a] && ok[b]) cv::line(wire_, px[a], px[b], cv::Scalar(110, 110, 110, 255), 1, cv::LINE_AA);
    }
  wire_device_ = device;
  return wire_;
}

void LandmarkEditor::set_background(const cv::Mat& rgba) {
  if (rgba.type() != CV_8UC4 || rgba.cols != intrinsics_.width || rgba.rows != intrinsics_.height)
    throw Error("the background is " + std::to_string(rgba.cols) + "x" + std::to_string(rgba.rows) +
                " (it must be the " + std::to_string(intrinsics_.width) + "x" + std::to_string(intrinsics_.height) +
                " RGBA image the landmarks are placed on)");
  background_ = rgba.clone();
  wire_.release();  // the cached wireframe was drawn on the old background
}

cv::Mat LandmarkEditor::draw() const {
  // Drawn straight in RGBA (the canvas's format): colours below are written R, G, B.
  cv::Mat view = wireframe(estimate()).clone();
  const auto& solve = session_.solve();
  const bool current = solve && session_.last_error().empty();
  for (size_t i = 0; i < session_.landmarks().size(); ++i) {
    const cv::Point c = to_pixel(shown_position(int(i)));
    const double residual = current && i < solve->residual_px.size() ? solve->residual_px[i] : -1;
    const cv::Scalar colour = residual < 0 ? cv::Scalar(255, 255, 255, 255) : residual_colour(residual, options_.accept_rms_px);
    const int arm = 9;
    cv::line(view, c - cv::Point(arm, 0), c + cv::Point(arm, 0), colour, 1, cv::LINE_8);
    cv::line(view, c - cv::Point(0, arm), c + cv::Point(0, arm), colour, 1, cv::LINE_8);
    if (int(i) == selected_) draw_selection_ring(view, c, arm + 4, cv::Scalar(0, 255, 255, 255));
    char text[32];
    if (residual >= 0)
      std::snprintf(text, sizeof text, "%.2f", residual);
    else
      std::snprintf(text, sizeof text, "-");
    put_text(view, text, c + cv::Point(arm + 3, -4), colour, 0.4);
  }
  // The corner: RMS and accept state, then what went wrong, then the keys.
  char line[200];
  if (current)
    std::snprintf(line, sizeof line, "RMS %.3f px over %zu landmarks (accept <= %.2f px): %s", solve->rms_px,
                  session_.landmarks().size(), options_.accept_rms_px,
                  solve->acceptable ? "Enter accepts" : "too large to accept");
  else
    std::snprintf(line, sizeof line, "no solve: %s", session_.last_error().c_str());
  put_text(view, line, {12, 24}, current && solve->acceptable ? cv::Scalar(80, 255, 80, 255) : cv::Scalar(255, 60, 60, 255));
  if (selected_ >= 0) {
    const calib::Vec2 p = shown_position(selected_);
    std::snprintf(line, sizeof line, "landmark %d: vertex %u at (%.2f, %.2f)", selected_,
                  session_.landmarks()[size_t(selected_)].vertex, p.x(), p.y());
    put_text(view, line, {12, 48}, cv::Scalar(0, 255, 255, 255));
  }
  if (!message_.empty()) put_text(view, message_, {12, 72}, cv::Scalar(255, 255, 255, 255));
  put_text(view, "drag crosses (Shift: slow) | arrows nudge (Shift 0.25 px) | n snap | Tab next | z undo | Enter accept | Esc quit",
           {12, intrinsics_.height - 12}, cv::Scalar(200, 200, 200, 255), 0.45);
  return view;
}

}  // namespace likeness::ui
