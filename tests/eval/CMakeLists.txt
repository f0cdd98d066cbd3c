# likeness eval: the measures on planted signals, the viseme baseline, the planted clip score,
# the folder and id lists (unit); the whole evaluation on shared GRID clips (data).
add_executable(eval_unit_tests
  metrics_test.cpp
  viseme_test.cpp
  clip_score_test.cpp
  corpus_timing_test.cpp
  eval_data_test.cpp)
target_include_directories(eval_unit_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(eval_unit_tests PRIVATE avatar_eval GTest::gtest_main likeness_warnings)
target_compile_definitions(eval_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(eval_unit_tests LABELS unit cpu)
