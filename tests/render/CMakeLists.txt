add_executable(render_tests golden_face_test.cpp)
target_link_libraries(render_tests PRIVATE likeness_test_support likeness_app GTest::gtest_main likeness_warnings)
likeness_discover_tests(render_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
