# Mesh format, topology operations and the committed prototype face.
add_executable(avatar_mesh_tests
  mesh_format_test.cpp
  mesh_corrupt_file_test.cpp
  boundary_loops_test.cpp
  prototype_face_test.cpp)
target_link_libraries(avatar_mesh_tests PRIVATE avatar_mesh GTest::gtest_main likeness_warnings)
target_compile_definitions(avatar_mesh_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(avatar_mesh_tests LABELS unit cpu)

# Golden images of the avatar built from the bundled photo (dlib points, fit, eyes, mouth) under
# lavapipe. Loads dlib's 99.7 MB predictor once (about 1 s): not a unit test.
add_executable(photo_avatar_golden_tests photo_avatar_golden_test.cpp)
target_link_libraries(photo_avatar_golden_tests PRIVATE likeness_default_photo_avatar likeness_photo_app
                      GTest::gtest_main likeness_warnings)
likeness_discover_tests(photo_avatar_golden_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# The mouth interior's procedural teeth and gums on a planted face (geometry and colours).
add_executable(mouth_teeth_tests mouth_teeth_test.cpp)
target_compile_definitions(mouth_teeth_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(mouth_teeth_tests PRIVATE avatar_photo GTest::gtest_main likeness_warnings)
likeness_discover_tests(mouth_teeth_tests LABELS unit cpu)
