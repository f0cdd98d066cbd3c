# likeness eval: the measures on planted signals, the viseme baseline, the planted clip score,
# the folder and id lists (unit); the whole evaluation on shared GRID clips (data).
add_executable(eval_unit_tests
  metrics_test.cpp
  viseme_test.cpp
  clip_score_test.cpp
  corpus_timing_test.cpp
  eval_data_test.cpp
  word_errors_test.cpp)
target_include_directories(eval_unit_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(eval_unit_tests PRIVATE avatar_eval GTest::gtest_main likeness_warnings)
target_compile_definitions(eval_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(eval_unit_tests LABELS unit cpu)

# The whole evaluation on three shared GRID s1 clips with the real tracker and aligner (data:
# FAILS when ../shared/data/grid-s1 is missing). The track cache stays in the build tree, so
# only the first run tracks.
add_executable(eval_data_tests eval_end_to_end_test.cpp)
target_include_directories(eval_data_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(eval_data_tests PRIVATE avatar_eval GTest::gtest_main likeness_warnings)
target_compile_definitions(eval_data_tests PRIVATE ${LIKENESS_TEST_DEFINES}
  LIKENESS_GRID_S1_DIR="${PROJECT_SOURCE_DIR}/../shared/data/grid-s1")
likeness_discover_tests(eval_data_tests LABELS cpu data)

# The command line: bad input ends with status 1 and a message naming the cause.
set(_likeness $<TARGET_FILE:likeness>)
set(_expect ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.sh)
set(_out ${PROJECT_BINARY_DIR}/test-output/eval/cli)
set(_models ${PROJECT_SOURCE_DIR}/avatar/models/grid-s1)
file(MAKE_DIRECTORY ${_out}/empty/video ${_out}/empty/align)
# One clip whose files pair up (the video is never opened: the model fails first).
file(WRITE ${_out}/one/video/bbaf2n.mp4 "not a video: these tests stop before any clip is read")
file(WRITE ${_out}/one/align/bbaf2n.align "0 10000 sil\n10000 20000 bin\n20000 30000 blue\n30000 40000 at\n40000 50000 f\n50000 60000 two\n60000 70000 now\n70000 75000 sil\n")
function(likeness_eval_failure name regex)
  add_test(NAME cli.eval_${name} COMMAND ${_expect} "${regex}" -- ${ARGN})
  set_tests_properties(cli.eval_${name} PROPERTIES LABELS "cli")
endfunction()
likeness_eval_failure(missing_data "data folder '/nonexistent/grid' does not exist"
  ${_likeness} eval --data /nonexistent/grid --model ${_models} --json ${_out}/x.json)
likeness_eval_failure(empty_data "no clip to evaluate"
  ${_likeness} eval --data ${_out}/empty --model ${_models} --json ${_out}/x.json --timing corpus)
likeness_eval_failure(missing_model "/nonexistent/model/landmarks.txt"
  ${_likeness} eval --data ${_out}/one --model /nonexistent/model --json ${_out}/x.json)
likeness_eval_failure(json_folder_missing "cannot write '/nonexistent/out/x.json'"
  ${_likeness} eval --data ${_out}/empty --model ${_models} --json /nonexistent/out/x.json)
likeness_eval_failure(bad_id_list "not_ids.txt:1: .* is not a clip id"
  ${_likeness} eval --data ${_out}/empty --model ${_models} --json ${_out}/x.json
  --ids ${CMAKE_CURRENT_SOURCE_DIR}/not_ids.txt)
# The committed models without their boundary corrections: the rest offset was fitted to other
# models than the folder now holds, which eval must refuse rather than apply.
file(COPY ${_models}/ DESTINATION ${_out}/stale_rest_offset PATTERN "boundary_corrections.txt" EXCLUDE
  PATTERN "report" EXCLUDE)
likeness_eval_failure(stale_rest_offset "rest_offset.txt was fitted to other models than this folder's"
  ${_likeness} eval --data ${_out}/one --model ${_out}/stale_rest_offset --json ${_out}/x.json --timing corpus)
add_test(NAME cli.eval_help COMMAND ${_likeness} eval --help)
set_tests_properties(cli.eval_help PROPERTIES LABELS "cli" PASS_REGULAR_EXPRESSION "--split")
