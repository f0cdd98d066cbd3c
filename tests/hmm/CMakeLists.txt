# HMM library tests: planted truth (sampled from known models and recovered), alignment,
# clustering, backoff for every CMU phone, the model file and its corrupt cases.
add_executable(avatar_hmm_tests
  baum_welch_test.cpp
  uniform_alignment_test.cpp
  forward_backward_test.cpp
  viterbi_test.cpp
  deltas_test.cpp
  durations_test.cpp
  triphones_test.cpp
  clustering_test.cpp
  backoff_test.cpp
  model_file_test.cpp
  pipeline_test.cpp)
target_include_directories(avatar_hmm_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(avatar_hmm_tests PRIVATE avatar_hmm GTest::gtest_main likeness_warnings)
target_compile_definitions(avatar_hmm_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(avatar_hmm_tests LABELS unit cpu)
