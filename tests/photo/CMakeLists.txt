# avatar/photo: the fit, the motion transfer, eyes, the package (planted truth, synthetic images).
add_executable(photo_tests warp_transfer_test.cpp eyes_test.cpp package_test.cpp)
target_compile_definitions(photo_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(photo_tests PRIVATE avatar_photo GTest::gtest_main likeness_warnings)
likeness_discover_tests(photo_tests LABELS unit cpu)

# Face detection on a reduced copy and its fallback, on the bundled photo scaled and padded;
# the embedded detector against dlib's (loads dlib's 99.7 MB predictor: cpu, not unit).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PHOTO_TEST_DLIB REQUIRED IMPORTED_TARGET dlib-1)
add_executable(photo_detection_tests detection_scale_test.cpp)
target_compile_definitions(photo_detection_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(photo_detection_tests PRIVATE avatar_photo PkgConfig::PHOTO_TEST_DLIB ${PHOTO_TEST_DLIB_LDFLAGS_OTHER}
                      GTest::gtest_main likeness_warnings)
get_target_property(_photo_test_dlib_includes PkgConfig::PHOTO_TEST_DLIB INTERFACE_INCLUDE_DIRECTORIES)
if(_photo_test_dlib_includes)
  target_include_directories(photo_detection_tests SYSTEM PRIVATE ${_photo_test_dlib_includes})
endif()
# dlib's decoding of its compressed detector (the byte comparison) is a header template: -O2.
set_source_files_properties(detection_scale_test.cpp PROPERTIES COMPILE_OPTIONS "-O2")
likeness_discover_tests(photo_detection_tests LABELS cpu)

# `likeness build` end to end (loads dlib's 99.7 MB predictor per run: cli, not unit).
add_test(NAME cli.build_photo
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_cli.sh $<TARGET_FILE:likeness> ${CMAKE_CURRENT_SOURCE_DIR}/inputs
          ${PROJECT_BINARY_DIR}/test-output/cli/build)
set_tests_properties(cli.build_photo PROPERTIES LABELS "cli" TIMEOUT 300)

# The figure of the 38 feature points in docs/avatar.md (not a test).
add_executable(photo_points_figure points_figure.cpp)
target_link_libraries(photo_points_figure PRIVATE avatar_photo likeness_warnings)
