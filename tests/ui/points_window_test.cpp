// `likeness points` in a real window on the X display (CI: Xvfb), driven by real X input from
// xdotool (XTEST: pointer motion, button and key presses as a user's): a drag and an arrow-key
// nudge end up in the saved file, read back the way `likeness build --points` reads it, and Esc
// leaves an existing file exactly as it was.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "avatar/photo/feature_points.h"
#include "tests/ui/child_process.h"
#include "tests/ui/planted_points.h"

namespace likeness {
namespace {

namespace fs = std::filesystem;
using test::shell;
using test::slurp;

constexpr int kMouthRightCorner = 28;
constexpr int kNoseTip = 24;

class PointsWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!test::window_test_preconditions(why)) GTEST_SKIP() << why;
    if (!test::has_xdotool())
      FAIL() << "xdotool is not installed (apt-get install xdotool): the window test drives the window with it";
    dir_ = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "ui" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    photo_ = dir_ / "planted_photo.png";
    cv::imwrite(photo_.string(), test::planted_photo());
    points_in_ = dir_ / "in.json";
    photo::save_points_json(test::planted_points(), points_in_);
    out_ = dir_ / "out.json";
  }

  // Starts `likeness points` at scale 1 (view pixel = photo pixel) and waits for its window.
  void start() {
    ASSERT_TRUE(app_.start({LIKENESS_BINARY, "points", photo_.string(), "--points", points_in_.string(), "-o",
                            out_.string(), "--scale", "1"},
                           dir_));
    ASSERT_TRUE(app_.wait_for_line("window ready", std::chrono::seconds(60))) << app_.err();
    // Window position on the screen (the window is not decorated: no window manager on Xvfb).
    const std::string id =
        shell("xdotool search --sync --onlyvisible --name 'likeness points: planted_photo.png' | head -1");
    std::istringstream geometry(shell("xdotool getwindowgeometry --shell " + id));
    for (std::string line; std::getline(geometry, line);) {
      if (line.rfind("X=", 0) == 0) window_x_ = std::stoi(line.substr(2));
      if (line.rfind("Y=", 0) == 0) window_y_ = std::stoi(line.substr(2));
    }
  }

  // Screen position of a photo pixel position (scale 1: the window's origin plus the pixel).
  std::string screen(double x, double y) const {
    return std::to_string(window_x_ + int(std::lround(x))) + " " + std::to_string(window_y_ + int(std::lround(y)));
  }

  // A drag from the point's pixel by (dx, dy) in steps, as a hand would move (each step is a
  // separate motion event; the sleeps let the program see them as a drag, not a jump).
  void drag_point(int index, int dx, int dy) {
    const double x = test::planted_points().xy(index, 0), y = test::planted_points().xy(index, 1);
    std::string cmd = "xdotool mousemove " + screen(x, y) + " sleep 0.2 mousedown 1 sleep 0.2";
    for (int s = 1; s <= 4; ++s) cmd += " mousemove " + screen(x + dx * s / 4.0, y + dy * s / 4.0) + " sleep 0.1";
    shell(cmd + " mouseup 1 sleep 0.2");
  }

  fs::path dir_, photo_, points_in_, out_;
  test::ChildProcess app_;
  int window_x_ = 0, window_y_ = 0;
};

TEST_F(PointsWindow, DragNudgeAndSaveReachTheFile) {
  start();
  drag_point(kMouthRightCorner, 9, -6);
  shell("xdotool key Right sleep 0.1 key Right sleep 0.1 key shift+Down sleep 0.2 key s");
  ASSERT_TRUE(app_.wait_for_line("saved", std::chrono::seconds(20))) << app_.out() << app_.err();
  shell("xdotool key Escape");
  EXPECT_EQ(app_.wait_exit(std::chrono::seconds(20)), 0) << app_.err();

  const photo::FeaturePoints planted = test::planted_points();
  const photo::FeaturePoints saved = photo::load_points_json(out_);  // as `likeness build --points` reads it
  EXPECT_EQ(saved.source, "manual");
  // The pointer lands on whole pixels; the grab keeps the point's offset from it, so the drag
  // moves the point by exactly (9, -6); then 2 x Right (+1 px) and Shift+Down (+0.25 px).
  EXPECT_NEAR(saved.xy(kMouthRightCorner, 0), planted.xy(kMouthRightCorner, 0) + 9 + 2, 2e-3);
  EXPECT_NEAR(saved.xy(kMouthRightCorner, 1), planted.xy(kMouthRightCorner, 1) - 6 + 0.25, 2e-3);
  for (int i = 0; i < photo::kFeatureCount; ++i)
    if (i != kMouthRightCorner) {
      EXPECT_LT((saved.xy.row(i) - planted.xy.row(i)).norm(), 2e-3) << photo::feature_definitions()[size_t(i)].name;
    }
}

TEST_F(PointsWindow, UndoInTheWindowAndEscLeaveTheOldFileUntouched) {
  {
    std::ofstream f(out_);
    f << "an earlier file\n";
  }
  const auto mtime = fs::last_write_time(out_);
  start();
  drag_point(kNoseTip, 12, 12);
  shell("xdotool key ctrl+z sleep 0.2");
  drag_point(kNoseTip, -5, 0);
  shell("xdotool key Escape");
  EXPECT_EQ(app_.wait_exit(std::chrono::seconds(20)), 0) << app_.err();
  EXPECT_EQ(slurp(out_), "an earlier file\n");
  EXPECT_EQ(fs::last_write_time(out_), mtime);
  EXPECT_NE(app_.err().find("unsaved edits"), std::string::npos) << "the edits reached the program";
}

TEST_F(PointsWindow, UndoneDragIsNotSaved) {
  start();
  drag_point(kNoseTip, 12, 12);
  shell("xdotool key z sleep 0.2 key Return");
  ASSERT_TRUE(app_.wait_for_line("saved", std::chrono::seconds(20))) << app_.out() << app_.err();
  shell("xdotool key Escape");
  EXPECT_EQ(app_.wait_exit(std::chrono::seconds(20)), 0) << app_.err();
  const photo::FeaturePoints saved = photo::load_points_json(out_);
  EXPECT_LT((saved.xy - test::planted_points().xy).cwiseAbs().maxCoeff(), 2e-3);
}

}  // namespace
}  // namespace likeness
