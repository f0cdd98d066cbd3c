// The points editor's logic without a window: events in (view pixels), points, fit and files
// out. Planted points (tests/ui/planted_points.h) make every expected number known.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "kiosk/ui/points_editor.h"
#include "tests/ui/planted_points.h"

namespace likeness {
namespace {

namespace fs = std::filesystem;
using ui::Key;
using ui::UiEvent;

fs::path output_dir() {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "ui" / "points_editor";
  fs::create_directories(dir);
  return dir;
}

ui::PointsEditor make_editor(const fs::path& output = output_dir() / "unused.json") {
  return ui::PointsEditor(test::planted_photo(), test::planted_points(), test::planted_prototype(), output);
}

cv::Point2d view_of(const ui::PointsEditor& editor, int index) {
  return editor.view().to_view({editor.points().xy(index, 0), editor.points().xy(index, 1)});
}

// A drag as the window delivers it: press on the point, several moves, release.
void drag(ui::PointsEditor& editor, cv::Point2d from, cv::Point2d by, int steps = 5) {
  editor.handle(ui::mouse_event(UiEvent::Type::MouseDown, from.x, from.y));
  for (int s = 1; s <= steps; ++s)
    editor.handle(ui::mouse_event(UiEvent::Type::MouseMove, from.x + by.x * s / steps, from.y + by.y * s / steps));
  editor.handle(ui::mouse_event(UiEvent::Type::MouseUp, from.x + by.x, from.y + by.y));
}

constexpr int kMouthRightCorner = 28;
constexpr int kNoseTip = 24;

TEST(PhotoView, FitsAndInverts) {
  const ui::PhotoView v = ui::PhotoView::fit(400, 480, 1000, 600);
  EXPECT_DOUBLE_EQ(v.scale, 1.25);  // height-limited
  EXPECT_DOUBLE_EQ(v.offset_x, 250.0);
  EXPECT_DOUBLE_EQ(v.offset_y, 0.0);
  const cv::Point2d p = v.to_photo(v.to_view({123.25, 77.5}));
  EXPECT_NEAR(p.x, 123.25, 1e-12);
  EXPECT_NEAR(p.y, 77.5, 1e-12);
  // Window scale: 90% of a 1920x1080 monitor, at most 2x.
  EXPECT_NEAR(ui::window_scale_for(4000, 3000, 1920, 1080), 0.9 * 1080 / 3000, 1e-12);
  EXPECT_DOUBLE_EQ(ui::window_scale_for(200, 200, 1920, 1080), 2.0);
}

TEST(PointsEditor, DragMovesThePointUnderThePointerOnly) {
  ui::PointsEditor editor = make_editor();
  editor.set_view_size(800, 960);  // 2 view pixels per photo pixel
  ASSERT_DOUBLE_EQ(editor.view().scale, 2.0);
  const auto before = editor.points().xy;
  // Grab 3 view pixels off the point's centre: the point keeps that offset, it does not jump.
  const cv::Point2d at = view_of(editor, kMouthRightCorner) + cv::Point2d(3, -2);
  drag(editor, at, {20, 10});
  EXPECT_EQ(editor.selected(), kMouthRightCorner);
  EXPECT_NEAR(editor.points().xy(kMouthRightCorner, 0), before(kMouthRightCorner, 0) + 10.0, 1e-9);
  EXPECT_NEAR(editor.points().xy(kMouthRightCorner, 1), before(kMouthRightCorner, 1) + 5.0, 1e-9);
  for (int i = 0; i < photo::kFeatureCount; ++i)
    if (i != kMouthRightCorner) {
      EXPECT_EQ(editor.points().xy.row(i), before.row(i)) << "point " << i;
    }
  EXPECT_TRUE(editor.modified());
  EXPECT_EQ(editor.undo_depth(), 1u) << "a whole drag is one undo step";
}

TEST(PointsEditor, PickTakesTheNearestWithinTheRadiusAndEmptyClicksEditNothing) {
  ui::PointsEditor editor = make_editor();
  const cv::Point2d nose = view_of(editor, kNoseTip);
  EXPECT_EQ(editor.pick(nose + cv::Point2d(1, 1)), kNoseTip);
  EXPECT_EQ(editor.pick({2, 2}), -1);  // the image corner: no point near
  const auto before = editor.points().xy;
  drag(editor, {2, 2}, {30, 30});
  EXPECT_EQ(editor.selected(), -1);
  EXPECT_EQ(editor.points().xy, before);
  EXPECT_FALSE(editor.modified());
  // A click on a point without moving selects it and edits nothing.
  editor.handle(ui::mouse_event(UiEvent::Type::MouseDown, nose.x, nose.y));
  editor.handle(ui::mouse_event(UiEvent::Type::MouseUp, nose.x, nose.y));
  EXPECT_EQ(editor.selected(), kNoseTip);
  EXPECT_EQ(editor.undo_depth(), 0u);
}

TEST(PointsEditor, ArrowsNudgeOnePixelAndAQuarterWithShift) {
  ui::PointsEditor editor = make_editor();
  editor.select(kNoseTip);
  const Eigen::RowVector2d start = editor.points().xy.row(kNoseTip);
  editor.handle(ui::key_event(Key::Right));
  editor.handle(ui::key_event(Key::Right, 0, /*repeat=*/true));  // held down: keeps moving
  editor.handle(ui::key_event(Key::Up, ui::kShift));
  const Eigen::RowVector2d moved = editor.points().xy.row(kNoseTip) - start;
  EXPECT_NEAR(moved.x(), 2.0, 1e-12);
  EXPECT_NEAR(moved.y(), -0.25, 1e-12);
  // Nothing selected: arrows do nothing.
  editor.select(-1);
  const auto before = editor.points().xy;
  editor.handle(ui::key_event(Key::Left));
  EXPECT_EQ(editor.points().xy, before);
}

TEST(PointsEditor, UndoRestoresEveryStepInOrder) {
  ui::PointsEditor editor = make_editor();
  const auto original = editor.points().xy;
  const Eigen::MatrixX2d original_mesh = editor.mesh_xy();
  drag(editor, view_of(editor, kMouthRightCorner), {15, 0});
  const auto after_drag = editor.points().xy;
  editor.handle(ui::key_event(Key::Down));
  editor.handle(ui::key_event(Key::Z));
  EXPECT_EQ(editor.points().xy, after_drag);
  editor.handle(ui::key_event(Key::Z, ui::kControl));  // Ctrl+Z too
  EXPECT_EQ(editor.points().xy, original);
  EXPECT_LT((editor.mesh_xy() - original_mesh).cwiseAbs().maxCoeff(), 1e-9) << "the fit follows the undo";
  EXPECT_FALSE(editor.undo());
}

TEST(PointsEditor, PointsStayInsideTheImage) {
  ui::PointsEditor editor = make_editor();
  drag(editor, view_of(editor, kNoseTip), {-2000, 5000});
  EXPECT_DOUBLE_EQ(editor.points().xy(kNoseTip, 0), 0.0);
  EXPECT_DOUBLE_EQ(editor.points().xy(kNoseTip, 1), double(test::kPlantedHeight));
}

TEST(PointsEditor, SaveWritesWhatBuildReads) {
  const fs::path out = output_dir() / "saved.json";
  fs::remove(out);
  ui::PointsEditor editor = make_editor(out);
  drag(editor, view_of(editor, kMouthRightCorner), {7, -3});
  editor.handle(ui::key_event(Key::S));
  ASSERT_TRUE(fs::exists(out)) << editor.message();
  EXPECT_FALSE(editor.modified());
  // `likeness build --points` reads the file with load_points_json.
  const photo::FeaturePoints back = photo::load_points_json(out);
  EXPECT_EQ(back.source, "manual");
  EXPECT_EQ(back.image_width, test::kPlantedWidth);
  EXPECT_EQ(back.image_height, test::kPlantedHeight);
  EXPECT_LT((back.xy - editor.points().xy).cwiseAbs().maxCoeff(), 5e-4) << "3 decimals in the file";
  EXPECT_NEAR(back.xy(kMouthRightCorner, 0), test::planted_points().xy(kMouthRightCorner, 0) + 7.0, 5e-4);
  // Enter saves too, again after a further edit.
  editor.select(kNoseTip);
  editor.handle(ui::key_event(Key::Left));
  editor.handle(ui::key_event(Key::Enter));
  EXPECT_NEAR(photo::load_points_json(out).xy(kNoseTip, 0), test::planted_points().xy(kNoseTip, 0) - 1.0, 5e-4);
}

TEST(PointsEditor, EscQuitsWithoutWriting) {
  const fs::path out = output_dir() / "esc.json";
  {
    std::ofstream f(out);
    f << "the old file\n";
  }
  ui::PointsEditor editor = make_editor(out);
  drag(editor, view_of(editor, kNoseTip), {10, 10});
  EXPECT_EQ(editor.handle(ui::key_event(Key::Escape)), ui::PointsEditor::Command::Quit);
  EXPECT_EQ(editor.handle({UiEvent::Type::Close}), ui::PointsEditor::Command::Quit);
  std::ifstream f(out);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "the old file\n");
}

TEST(PointsEditor, SaveFailureIsReportedAndNothingIsWritten) {
  ui::PointsEditor editor = make_editor("/proc/likeness-no-such-dir/x.json");
  EXPECT_FALSE(editor.save());
  EXPECT_NE(editor.message().find("not saved"), std::string::npos) << editor.message();
}

TEST(PointsEditor, MovingAPointMovesTheMeshThereAndNotFarAway) {
  ui::PointsEditor editor = make_editor();
  const Eigen::MatrixX2d before = editor.mesh_xy();
  const uint32_t corner_vertex = photo::feature_definitions()[kMouthRightCorner].prototype_vertex;
  // The planted fit is the prototype scaled: the corner vertex is at its feature point.
  EXPECT_LT((before.row(corner_vertex) - editor.points().xy.row(kMouthRightCorner)).norm(), 1e-6);
  const uint64_t fits = editor.fits();
  drag(editor, view_of(editor, kMouthRightCorner), {-12, 0}, 4);
  EXPECT_GE(editor.fits(), fits + 4) << "refitted on every move of the drag (the live preview)";
  const Eigen::MatrixX2d after = editor.mesh_xy();
  const auto moved = [&](Eigen::Index v) { return (after.row(v) - before.row(v)).norm(); };
  // The spline interpolates: the corner vertex follows its point by the full 12 px.
  EXPECT_NEAR(moved(corner_vertex), 12.0, 1e-6);
  // Vertices near the corner follow most of the way; those far from it (over 40% of the face
  // width away: measured 0.73 px at most, against 1.8 px at 30-40%) hardly move, and the other
  // 37 feature vertices not at all.
  const double face_width = before.col(0).maxCoeff() - before.col(0).minCoeff();
  double near_moved = 0, far_moved = 0;
  for (Eigen::Index v = 0; v < before.rows(); ++v) {
    const double d = (before.row(v) - before.row(corner_vertex)).norm();
    if (v != corner_vertex && d < 0.05 * face_width) near_moved = std::max(near_moved, moved(v));
    if (d > 0.4 * face_width) far_moved = std::max(far_moved, moved(v));
  }
  EXPECT_GT(near_moved, 3.0) << "px";
  EXPECT_LT(far_moved, 1.2) << "px, i.e. under a tenth of the drag";
  for (int i = 0; i < photo::kFeatureCount; ++i)
    if (i != kMouthRightCorner) {
      EXPECT_LT(moved(photo::feature_definitions()[size_t(i)].prototype_vertex), 1e-6) << "feature " << i;
    }
}

TEST(PointsEditor, PointsWithNoFitKeepTheLastMeshAndRefuseToSave) {
  const fs::path out = output_dir() / "no_fit.json";
  fs::remove(out);
  ui::PointsEditor editor = make_editor(out);
  // The right eye's four points dragged past the left eye, one by one: once the eyes are
  // swapped the fit fails, and the mesh shown stays the one from before that move.
  const double far_right = editor.points().xy.col(0).maxCoeff();
  int moves = 0;
  for (int i : {15, 16, 17, 18}) {
    const Eigen::MatrixX2d last_good = editor.mesh_xy();
    editor.move_point(i, Eigen::RowVector2d(far_right + 5 + i, 200.0 + i));
    ++moves;
    if (!editor.fit_error().empty()) {
      EXPECT_EQ(editor.mesh_xy(), last_good);
      break;
    }
  }
  EXPECT_NE(editor.fit_error().find("right eye"), std::string::npos) << editor.fit_error();
  EXPECT_FALSE(editor.save());
  EXPECT_FALSE(fs::exists(out));
  for (int k = 0; k < moves; ++k) editor.undo();
  EXPECT_TRUE(editor.fit_error().empty());
  EXPECT_TRUE(editor.save()) << editor.message();
}

TEST(PointsEditor, RefusesPointsOfAnotherImageSize) {
  photo::FeaturePoints p = test::planted_points();
  p.image_width = 401;
  EXPECT_THROW(ui::PointsEditor(test::planted_photo(), p, test::planted_prototype(), "x.json"), Error);
}

TEST(PointsEditor, DrawsThePointsWhereTheyAre) {
  ui::PointsEditor editor = make_editor();
  editor.set_view_size(600, 500);
  const cv::Mat view = editor.draw();
  ASSERT_EQ(view.type(), CV_8UC4);
  ASSERT_EQ(view.cols, 600);
  ASSERT_EQ(view.rows, 500);
  // The mouth corner's dot is red (mouth group, RGBA 255 80 80) at its view position.
  const cv::Point2d c = view_of(editor, kMouthRightCorner);
  const cv::Vec4b px = view.at<cv::Vec4b>(int(std::lround(c.y)), int(std::lround(c.x)));
  EXPECT_EQ(px, cv::Vec4b(255, 80, 80, 255));
  // Letterbox: the photo (400x480 at 500/480) is centred; the far left column is the bar.
  EXPECT_EQ(view.at<cv::Vec4b>(250, 2), cv::Vec4b(40, 40, 40, 255));
}

}  // namespace
}  // namespace likeness
