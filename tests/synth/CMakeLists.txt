# Synthesis tests: planted truth (a small HMM set with known means), the committed GRID models
# for every English phone, blink and gaze statistics over long seeded runs, the motion-track file.
add_executable(avatar_synth_tests
  state_sequence_test.cpp
  mlpg_test.cpp
  trajectory_test.cpp
  committed_model_test.cpp
  blink_test.cpp
  gaze_test.cpp
  motion_file_test.cpp)
target_include_directories(avatar_synth_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(avatar_synth_tests PRIVATE avatar_synth GTest::gtest_main likeness_warnings)
target_compile_definitions(avatar_synth_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(avatar_synth_tests LABELS unit cpu)
