# Mesh format, topology operations and the committed prototype face.
add_executable(avatar_mesh_tests
  mesh_format_test.cpp
  mesh_corrupt_file_test.cpp
  boundary_loops_test.cpp
  prototype_face_test.cpp)
target_link_libraries(avatar_mesh_tests PRIVATE avatar_mesh GTest::gtest_main likeness_warnings)
target_compile_definitions(avatar_mesh_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(avatar_mesh_tests LABELS unit cpu)
