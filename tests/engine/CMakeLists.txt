add_executable(engine_tests context_test.cpp memory_test.cpp frames_test.cpp motion_pass_test.cpp)
target_link_libraries(engine_tests PRIVATE likeness_test_support engine GTest::gtest_main likeness_warnings)
likeness_discover_tests(engine_tests LABELS vulkan unit ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

add_executable(engine_cpu_tests face_bounds_test.cpp)
target_link_libraries(engine_cpu_tests PRIVATE likeness_test_support engine GTest::gtest_main likeness_warnings)
likeness_discover_tests(engine_cpu_tests LABELS unit cpu)
