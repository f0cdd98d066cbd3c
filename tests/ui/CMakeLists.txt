# kiosk/ui: the interactive tools. Their logic without a window (unit), and the programs in a
# real window on the X display driven by xdotool (window, cli).
add_executable(ui_unit_tests points_editor_test.cpp)
target_compile_definitions(ui_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(ui_unit_tests PRIVATE kiosk_ui GTest::gtest_main likeness_warnings)
likeness_discover_tests(ui_unit_tests LABELS unit cpu)

# One window test at a time per display (RESOURCE_LOCK): another test's window under the
# pointer would take the input.
add_executable(ui_window_tests points_window_test.cpp)
target_compile_definitions(ui_window_tests PRIVATE ${LIKENESS_TEST_DEFINES} LIKENESS_BINARY="$<TARGET_FILE:likeness>")
target_link_libraries(ui_window_tests PRIVATE avatar_photo ${OpenCV_LIBS} GTest::gtest_main likeness_warnings)
add_dependencies(ui_window_tests likeness)
likeness_discover_tests(ui_window_tests LABELS window cli RESOURCE_LOCK x_display
                        ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
