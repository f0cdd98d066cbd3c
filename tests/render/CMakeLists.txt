add_executable(render_tests golden_face_test.cpp)
target_link_libraries(render_tests PRIVATE likeness_test_support likeness_app GTest::gtest_main likeness_warnings)
likeness_discover_tests(render_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# The avatar's whole frame (eyeballs, mouth interior, face, composite) on the prototype stand-in.
add_executable(avatar_render_tests avatar_golden_test.cpp)
target_link_libraries(avatar_render_tests PRIVATE likeness_test_support likeness_app GTest::gtest_main likeness_warnings)
likeness_discover_tests(avatar_render_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# Post-process anti-aliasing (engine/fxaa_pass.h): planted silhouette and a photo-avatar golden.
add_executable(fxaa_render_tests fxaa_test.cpp)
target_link_libraries(fxaa_render_tests PRIVATE likeness_default_photo_avatar likeness_photo_app likeness_app
                      GTest::gtest_main likeness_warnings)
likeness_discover_tests(fxaa_render_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
