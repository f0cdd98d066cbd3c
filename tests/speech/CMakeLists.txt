add_executable(speech_tests lexicon_test.cpp)
target_link_libraries(speech_tests PRIVATE avatar_speech GTest::gtest_main likeness_warnings)
likeness_discover_tests(speech_tests LABELS unit cpu)
