#pragma once
// The shared GRID s1 clips (../shared/data/grid-s1, CC BY 4.0, Cooke et al. 2006). The data tests
// fail, not skip, when the folder is missing: CI has it, and a silent skip would hide a broken
// checkout.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "avatar/capture/dataset_tracker.h"

namespace likeness::capture::test {

inline std::filesystem::path grid_dir() { return LIKENESS_GRID_S1_DIR; }

inline std::filesystem::path grid_video(const std::string& id) {
  return grid_dir() / "video" / (id + ".mp4");
}

inline std::filesystem::path grid_align(const std::string& id) {
  return grid_dir() / "align" / (id + ".align");
}

inline ClipJob grid_job(const std::string& id) { return {id, grid_video(id)}; }

// A clean folder for one test's outputs under the build tree.
inline std::filesystem::path fresh_output_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "capture" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

class GridDataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::is_directory(grid_dir() / "video") &&
                std::filesystem::is_directory(grid_dir() / "align"))
        << "GRID s1 data not found at " << grid_dir()
        << " (expected video/*.mp4 and align/*.align): the capture data tests need the shared "
           "folder ../shared/data/grid-s1 next to the project root";
  }
};

}  // namespace likeness::capture::test
