# avatar/photo: the fit, the motion transfer, eyes, the package (planted truth, synthetic images).
add_executable(photo_tests warp_transfer_test.cpp eyes_test.cpp package_test.cpp)
target_compile_definitions(photo_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(photo_tests PRIVATE avatar_photo GTest::gtest_main likeness_warnings)
likeness_discover_tests(photo_tests LABELS unit cpu)

# `likeness build` end to end (loads dlib's 99.7 MB predictor per run: cli, not unit).
add_test(NAME cli.build_photo
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_cli.sh $<TARGET_FILE:likeness> ${CMAKE_CURRENT_SOURCE_DIR}/inputs
          ${PROJECT_BINARY_DIR}/test-output/cli/build)
set_tests_properties(cli.build_photo PROPERTIES LABELS "cli" TIMEOUT 300)

# The figure of the 38 feature points in docs/avatar.md (not a test).
add_executable(photo_points_figure points_figure.cpp)
target_link_libraries(photo_points_figure PRIVATE avatar_photo likeness_warnings)
