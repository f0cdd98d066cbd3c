add_executable(motion_tests pca_align_test.cpp tps_test.cpp landmark_map_test.cpp basis_file_test.cpp)
target_compile_definitions(motion_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(motion_tests PRIVATE avatar_motion GTest::gtest_main likeness_warnings)
likeness_discover_tests(motion_tests LABELS unit cpu)
