find_package(GTest REQUIRED)
include(GoogleTest)

# Tests find their inputs (golden images, committed models) through these absolute paths and
# write their outputs (actual and diff images) under the build tree.
set(LIKENESS_TEST_DEFINES
  LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LIKENESS_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")

add_subdirectory(engine)
add_subdirectory(avatar)
add_subdirectory(kiosk)
