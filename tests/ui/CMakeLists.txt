# kiosk/ui: the interactive tools. Their logic without a window (unit), and the programs in a
# real window on the X display driven by xdotool (window, cli).
add_executable(ui_unit_tests points_editor_test.cpp landmark_editor_test.cpp)
target_compile_definitions(ui_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(ui_unit_tests PRIVATE kiosk_ui GTest::gtest_main likeness_warnings)
likeness_discover_tests(ui_unit_tests LABELS unit cpu)

# One window test at a time per display (RESOURCE_LOCK): another test's window under the
# pointer would take the input.
add_executable(ui_window_tests points_window_test.cpp calib_window_test.cpp)
target_compile_definitions(ui_window_tests PRIVATE ${LIKENESS_TEST_DEFINES} LIKENESS_BINARY="$<TARGET_FILE:likeness>")
find_package(OpenCV REQUIRED COMPONENTS videoio)
target_link_libraries(ui_window_tests PRIVATE kiosk_ui opencv_videoio GTest::gtest_main likeness_warnings)
add_dependencies(ui_window_tests likeness)
likeness_discover_tests(ui_window_tests LABELS window cli RESOURCE_LOCK x_display
                        ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# Bad input: exit status 1, the cause named, before any window opens (tests/cli/expect_failure.sh).
set(ui_expect ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.sh)
set(ui_inputs ${PROJECT_SOURCE_DIR}/tests/cli/inputs)
set(ui_out ${PROJECT_BINARY_DIR}/test-output/ui/cli)
function(likeness_ui_failure name labels regex)
  add_test(NAME cli.${name} COMMAND ${ui_expect} "${regex}" -- ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "${labels}")
endfunction()
likeness_ui_failure(points_missing_photo "cli" "cannot read '/nonexistent/photo.png'"
  $<TARGET_FILE:likeness> points /nonexistent/photo.png -o ${ui_out}/x.json)
likeness_ui_failure(points_not_a_photo "cli" "not_an_image.png"
  $<TARGET_FILE:likeness> points ${ui_inputs}/not_an_image.png -o ${ui_out}/x.json)
likeness_ui_failure(points_file_not_json "cli" "three_vertex.basis: not valid JSON"
  $<TARGET_FILE:likeness> points ${PROJECT_SOURCE_DIR}/avatar/photo/default/astronaut.png
  --points ${ui_inputs}/three_vertex.basis -o ${ui_out}/x.json)
likeness_ui_failure(capture_without_camera_model "cli" "camera's model is needed"
  $<TARGET_FILE:likeness> calib capture --camera /nonexistent.avi --out ${ui_out}/rig)
likeness_ui_failure(capture_missing_camera "cli" "no camera at '/nonexistent/camera.avi'"
  $<TARGET_FILE:likeness> calib capture --camera /nonexistent/camera.avi --simulated nominal --out ${ui_out}/rig)
likeness_ui_failure(manual_window_bad_landmarks "cli" "three_vertex.basis:1: expected 'likeness-landmarks 1'"
  $<TARGET_FILE:likeness> calib manual-window --landmarks ${ui_inputs}/three_vertex.basis -o ${ui_out}/c.json)
