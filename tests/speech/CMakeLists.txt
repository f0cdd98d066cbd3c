add_executable(speech_tests lexicon_test.cpp)
target_link_libraries(speech_tests PRIVATE avatar_speech GTest::gtest_main likeness_warnings)
likeness_discover_tests(speech_tests LABELS unit cpu)

add_executable(espeak_tests
  espeak_phones_test.cpp espeak_text_test.cpp espeak_stress_test.cpp espeak_timing_test.cpp
  espeak_child_process_test.cpp espeak_synthesizer_test.cpp espeak_phone_export_test.cpp)
target_link_libraries(espeak_tests PRIVATE avatar_speech_espeak avatar_speech avatar_common GTest::gtest_main likeness_warnings)
target_compile_definitions(espeak_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(espeak_tests LABELS unit cpu)
