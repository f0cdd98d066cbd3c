// The manual calibration window's logic without a window, on the simulated rig: the installer's
// drags (as events, projector pixels) onto where the true projector lights each landmark solve
// the projector; slow drag, nudge, snap, undo and the accept rule behave as the keys say.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "calib/calibration_file.h"
#include "calib/refraction.h"
#include "calib/sim_rig.h"
#include "kiosk/ui/landmark_editor.h"

namespace likeness {
namespace {

namespace fs = std::filesystem;
using calib::Vec2;
using ui::Key;
using ui::UiEvent;

const calib::Surface& surface() {
  static const calib::Surface s = calib::load_surface(mesh::prototype_mesh_path());
  return s;
}

const calib::SimRig& rig() {
  static const calib::SimRig r = calib::make_sim_rig(calib::SimSettings::preset("nominal"), surface());
  return r;
}

fs::path output_dir() {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "ui" / "landmark_editor";
  fs::create_directories(dir);
  return dir;
}

ui::LandmarkEditor make_editor(const fs::path& out = output_dir() / "unused.json") {
  const calib::Intrinsics& in = rig().projector.intrinsics;
  return ui::LandmarkEditor(surface(), in, rig().glass, {}, ui::initial_projector_pose(surface(), in), out);
}

Vec2 truth_of(uint32_t vertex) {
  Vec2 p;
  EXPECT_TRUE(calib::project_through_glass(rig().projector, rig().glass, surface().positions[vertex], p));
  return p;
}

void drag(ui::LandmarkEditor& editor, Vec2 from, Vec2 to, int mods = 0, int steps = 4) {
  editor.handle(ui::mouse_event(UiEvent::Type::MouseDown, from.x(), from.y()));
  for (int s = 1; s <= steps; ++s) {
    const Vec2 p = from + (to - from) * double(s) / steps;
    editor.handle(ui::mouse_event(UiEvent::Type::MouseMove, p.x(), p.y(), mods));
  }
  editor.handle(ui::mouse_event(UiEvent::Type::MouseUp, to.x(), to.y()));
}

// Every landmark dragged onto where the true projector lights its vertex.
void place_all_on_truth(ui::LandmarkEditor& editor) {
  for (size_t i = 0; i < editor.session().landmarks().size(); ++i) {
    const auto l = editor.session().landmarks()[i];
    drag(editor, l.projector, truth_of(l.vertex));
  }
}

TEST(LandmarkEditor, StartsFromTheFirstEstimateWithEveryLandmarkInside) {
  ui::LandmarkEditor editor = make_editor();
  EXPECT_EQ(editor.session().landmarks().size(), calib::prototype_landmark_vertices().size());
  ASSERT_TRUE(editor.session().solve());
  EXPECT_LT(editor.session().solve()->rms_px, 1e-3) << "the landmarks are the estimate's own projections";
  EXPECT_FALSE(editor.undo()) << "the starting landmarks are not an edit";
}

TEST(LandmarkEditor, DraggingOntoTheTruthSolvesTheProjectorAndAcceptWritesIt) {
  const fs::path out = output_dir() / "accepted.json";
  fs::remove(out);
  ui::LandmarkEditor editor = make_editor(out);
  // The first estimate is far from the true projector (a negative control for what follows).
  const auto misreg = [&](const calib::Device& d) {
    double worst = 0;
    for (const auto& l : editor.session().landmarks()) {
      Vec2 e;
      calib::project_with_model(d, rig().glass, calib::GlassModel::Apparent, surface().positions[l.vertex], e);
      worst = std::max(worst, (e - truth_of(l.vertex)).norm());
    }
    return worst;
  };
  EXPECT_GT(misreg(editor.estimate()), 5.0) << "px: the start must be off, or the test proves nothing";
  place_all_on_truth(editor);
  ASSERT_TRUE(editor.session().solve());
  EXPECT_LT(editor.session().solve()->rms_px, 0.1) << "px (only the paraxial model's own error is left)";
  EXPECT_LT(misreg(editor.estimate()), 0.2) << "px";
  EXPECT_EQ(editor.handle(ui::key_event(Key::Enter)), ui::LandmarkEditor::Command::Accepted) << editor.message();
  const calib::Calibration c = calib::load_calibration(out);
  EXPECT_EQ(c.surface_hash, surface().hash);
  EXPECT_EQ(c.stats.method, "manual");
  EXPECT_EQ(c.correspondences.size(), editor.session().landmarks().size());
  EXPECT_LT((c.projector.pose.centre() - rig().projector.pose.centre()).norm(), 30.0) << "mm at a 1000 mm throw";
}

TEST(LandmarkEditor, AcceptIsRefusedAboveOnePixelWithTheReason) {
  const fs::path out = output_dir() / "refused.json";
  fs::remove(out);
  ui::LandmarkEditor editor = make_editor(out);
  place_all_on_truth(editor);
  // One landmark dragged 8 px off its feature.
  const auto l = editor.session().landmarks()[3];
  drag(editor, l.projector, l.projector + Vec2(8, 0));
  ASSERT_TRUE(editor.session().solve());
  EXPECT_GT(editor.session().solve()->rms_px, 1.0);
  EXPECT_EQ(editor.handle(ui::key_event(Key::Enter)), ui::LandmarkEditor::Command::None);
  EXPECT_NE(editor.message().find("not accepted"), std::string::npos) << editor.message();
  EXPECT_NE(editor.message().find("above 1.00 px"), std::string::npos) << editor.message();
  EXPECT_FALSE(fs::exists(out));
  // Undo the bad drag: accepted again.
  EXPECT_TRUE(editor.undo());
  EXPECT_EQ(editor.handle(ui::key_event(Key::Enter)), ui::LandmarkEditor::Command::Accepted) << editor.message();
  EXPECT_TRUE(fs::exists(out));
}

TEST(LandmarkEditor, ShiftDragMovesAQuarterOfThePointer) {
  ui::LandmarkEditor editor = make_editor();
  const Vec2 start = editor.session().landmarks()[0].projector;
  // 20 px at full speed, then 20 px with Shift held (mid-drag): 20 + 5.
  editor.handle(ui::mouse_event(UiEvent::Type::MouseDown, start.x(), start.y()));
  editor.handle(ui::mouse_event(UiEvent::Type::MouseMove, start.x() + 20, start.y()));
  editor.handle(ui::mouse_event(UiEvent::Type::MouseMove, start.x() + 40, start.y() + 8, ui::kShift));
  EXPECT_NEAR(editor.shown_position(0).x(), start.x() + 25, 1e-9) << "shown mid-drag";
  editor.handle(ui::mouse_event(UiEvent::Type::MouseUp, start.x() + 40, start.y() + 8));
  EXPECT_NEAR(editor.session().landmarks()[0].projector.x(), start.x() + 25, 1e-9);
  EXPECT_NEAR(editor.session().landmarks()[0].projector.y(), start.y() + 2, 1e-9);
  EXPECT_TRUE(editor.undo()) << "the drag is one undo step";
  EXPECT_EQ(editor.session().landmarks()[0].projector, start);
  EXPECT_FALSE(editor.undo());
}

TEST(LandmarkEditor, ArrowsNudgeAndNSnapsToTheSolve) {
  ui::LandmarkEditor editor = make_editor();
  place_all_on_truth(editor);
  editor.select(5);
  const Vec2 before = editor.session().landmarks()[5].projector;
  editor.handle(ui::key_event(Key::Right));
  editor.handle(ui::key_event(Key::Down, ui::kShift));
  EXPECT_NEAR((editor.session().landmarks()[5].projector - before - Vec2(1, 0.25)).norm(), 0, 1e-12);
  // Off by 6 px, then snapped: it lands where the solve (made with it off) projects its vertex.
  for (int i = 0; i < 5; ++i) editor.handle(ui::key_event(Key::Right));
  const double rms_off = editor.session().solve()->rms_px;
  Vec2 expected;
  calib::project_with_model(editor.estimate(), rig().glass, calib::GlassModel::Apparent,
                            surface().positions[editor.session().landmarks()[5].vertex], expected);
  editor.handle(ui::key_event(Key::N));
  EXPECT_LT((editor.session().landmarks()[5].projector - expected).norm(), 1e-9);
  EXPECT_LT(editor.session().solve()->rms_px, 0.5 * rms_off) << "the snap takes most of the error out";
  // Three undos: the snap and the last two nudges.
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(editor.undo());
  EXPECT_NEAR((editor.session().landmarks()[5].projector - before - Vec2(4, 0.25)).norm(), 0, 1e-12);
}

TEST(LandmarkEditor, EscQuitsWithoutWriting) {
  const fs::path out = output_dir() / "esc.json";
  fs::remove(out);
  ui::LandmarkEditor editor = make_editor(out);
  place_all_on_truth(editor);
  EXPECT_EQ(editor.handle(ui::key_event(Key::Escape)), ui::LandmarkEditor::Command::Quit);
  EXPECT_FALSE(fs::exists(out));
}

TEST(LandmarkEditor, DrawsTheCrossesInTheirResidualColour) {
  ui::LandmarkEditor editor = make_editor();
  const cv::Mat view = editor.draw();
  ASSERT_EQ(view.cols, rig().projector.intrinsics.width);
  ASSERT_EQ(view.rows, rig().projector.intrinsics.height);
  ASSERT_EQ(view.type(), CV_8UC4);
  // Residual ~0: green crosses (RGBA 80 255 80); the arm's end 8 px left of the centre.
  const Vec2 p = editor.session().landmarks()[0].projector;
  const cv::Vec4b arm = view.at<cv::Vec4b>(int(std::lround(p.y())), int(std::lround(p.x())) - 8);
  EXPECT_EQ(arm, cv::Vec4b(80, 255, 80, 255));
}

}  // namespace
}  // namespace likeness
