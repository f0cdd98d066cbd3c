# calib: geometry, Gray code and decoder, the simulated rig and its thresholds (docs/calibration.md).
add_executable(calib_unit_tests geometry_test.cpp gray_code_test.cpp calibration_file_test.cpp manual_solve_test.cpp
  camera_capture_test.cpp surface_export_test.cpp)
target_link_libraries(calib_unit_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_unit_tests LABELS unit cpu)

add_executable(calib_sim_tests simulated_rig_test.cpp)
target_link_libraries(calib_sim_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_sim_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_sim_tests LABELS cpu)

add_executable(calib_warp_tests warp_pass_test.cpp)
target_link_libraries(calib_warp_tests PRIVATE calib likeness_test_support GTest::gtest_main likeness_warnings)
likeness_discover_tests(calib_warp_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
