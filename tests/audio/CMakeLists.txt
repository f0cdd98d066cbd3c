# avatar_audio tests: planted sines (unit) and the audio of a shared GRID clip (data). The unit
# tests write FLAC with FFmpeg's encoder, so they link the libraries themselves.
find_package(PkgConfig REQUIRED)
pkg_check_modules(AUDIO_TEST_LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
add_executable(audio_tests audio_file_test.cpp encode_with_libav.cpp)
target_link_libraries(audio_tests PRIVATE avatar_audio avatar_common PkgConfig::AUDIO_TEST_LIBAV GTest::gtest_main likeness_warnings)
target_include_directories(audio_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(audio_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(audio_tests LABELS unit cpu)

add_executable(audio_data_tests audio_grid_test.cpp)
target_link_libraries(audio_data_tests PRIVATE avatar_audio avatar_capture GTest::gtest_main likeness_warnings)
target_compile_definitions(audio_data_tests PRIVATE ${LIKENESS_TEST_DEFINES}
  LIKENESS_GRID_S1_DIR="${PROJECT_SOURCE_DIR}/../shared/data/grid-s1")
likeness_discover_tests(audio_data_tests LABELS cpu data)
