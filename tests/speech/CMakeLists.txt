add_executable(speech_tests lexicon_test.cpp boundary_corrections_test.cpp)
target_link_libraries(speech_tests PRIVATE avatar_speech GTest::gtest_main likeness_warnings)
target_compile_definitions(speech_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(speech_tests LABELS unit cpu)

add_executable(espeak_tests
  espeak_phones_test.cpp espeak_text_test.cpp espeak_stress_test.cpp espeak_timing_test.cpp
  espeak_child_process_test.cpp espeak_worker_test.cpp espeak_synthesizer_test.cpp espeak_phone_export_test.cpp)
target_link_libraries(espeak_tests PRIVATE avatar_speech_espeak avatar_speech avatar_common GTest::gtest_main likeness_warnings)
target_compile_definitions(espeak_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(espeak_tests LABELS unit cpu)

# Recorded speech to phones (PocketSphinx): eSpeak's own speech as planted truth and bad input
# (cpu: the models load in seconds, too slow for the sanitizer run), and GRID s1 clips (data).
add_executable(speech_aligner_tests speech_aligner_test.cpp)
target_link_libraries(speech_aligner_tests PRIVATE avatar_speech_sphinx avatar_speech_espeak avatar_speech avatar_audio GTest::gtest_main likeness_warnings)
target_include_directories(speech_aligner_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(speech_aligner_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(speech_aligner_tests LABELS cpu)

add_executable(sphinx_parts_tests sphinx_parts_test.cpp)
target_link_libraries(sphinx_parts_tests PRIVATE avatar_speech_sphinx avatar_speech avatar_audio GTest::gtest_main likeness_warnings)
likeness_discover_tests(sphinx_parts_tests LABELS unit cpu)

# MLLR adaptation of the acoustic model: bad files refused, identity = none (cpu: loads the models).
add_executable(sphinx_mllr_tests sphinx_mllr_test.cpp)
target_link_libraries(sphinx_mllr_tests PRIVATE avatar_speech_sphinx avatar_speech_espeak avatar_speech avatar_audio avatar_common GTest::gtest_main likeness_warnings)
target_compile_definitions(sphinx_mllr_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(sphinx_mllr_tests LABELS cpu)

add_executable(speech_aligner_data_tests speech_aligner_grid_test.cpp)
target_link_libraries(speech_aligner_data_tests PRIVATE avatar_speech_sphinx avatar_speech avatar_audio avatar_capture GTest::gtest_main likeness_warnings)
target_include_directories(speech_aligner_data_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(speech_aligner_data_tests PRIVATE ${LIKENESS_TEST_DEFINES}
  LIKENESS_GRID_S1_DIR="${PROJECT_SOURCE_DIR}/../shared/data/grid-s1")
likeness_discover_tests(speech_aligner_data_tests LABELS cpu data)
