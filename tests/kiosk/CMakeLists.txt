# kiosk/window without a display: the letterbox arithmetic.
add_executable(kiosk_window_unit_tests letterbox_test.cpp)
target_link_libraries(kiosk_window_unit_tests PRIVATE kiosk_window GTest::gtest_main likeness_warnings)
likeness_discover_tests(kiosk_window_unit_tests LABELS unit)

# kiosk/app/utterance: the text front end started early and then used.
add_executable(kiosk_utterance_tests utterance_test.cpp)
target_link_libraries(kiosk_utterance_tests PRIVATE likeness_utterance GTest::gtest_main likeness_warnings)
# A recording through the speech aligner (PocketSphinx: not a unit test, too slow for the sanitizer run).
add_executable(kiosk_utterance_recording_tests utterance_recording_test.cpp)
target_link_libraries(kiosk_utterance_recording_tests PRIVATE likeness_utterance avatar_audio GTest::gtest_main likeness_warnings)
target_compile_definitions(kiosk_utterance_recording_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(kiosk_utterance_recording_tests LABELS cpu)
likeness_discover_tests(kiosk_utterance_tests LABELS unit cpu)

# kiosk/window on an X display (CI: Xvfb, DISPLAY set by ./run test). One window test at a
# time per display: a screenshot of a window covered by another test's window would be wrong.
add_executable(kiosk_window_tests window_test.cpp window_harness.cpp)
target_link_libraries(kiosk_window_tests PRIVATE likeness_test_support kiosk_window likeness_app glfw
                      GTest::gtest_main likeness_warnings)
# LIKENESS_VULKAN_TEST_ENV (tests/CMakeLists.txt): no LeakSanitizer under lavapipe.
likeness_discover_tests(kiosk_window_tests LABELS vulkan window RESOURCE_LOCK x_display
                        ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# kiosk/media: the MP4 writer, read back with FFmpeg's demuxer and OpenCV's reader.
find_package(OpenCV REQUIRED COMPONENTS videoio)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG_PROBE REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
add_executable(kiosk_media_tests mp4_writer_test.cpp rgba_to_yuv_test.cpp audio_player_test.cpp)
target_link_libraries(kiosk_media_tests PRIVATE kiosk_media PkgConfig::FFMPEG_PROBE opencv_videoio GTest::gtest_main likeness_warnings)
target_compile_definitions(kiosk_media_tests PRIVATE ${LIKENESS_TEST_DEFINES})
# Under LeakSanitizer, libdbus (which SDL's audio start-up loads) keeps a buffer for the life of
# the process: suppressed by name (tests/support/lsan.supp), everything else still reported.
set(media_test_env "")
if(LIKENESS_SANITIZE)
  set(media_test_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp")
endif()
likeness_discover_tests(kiosk_media_tests LABELS unit ENVIRONMENT "${media_test_env}")

# kiosk/playback on Xvfb: the audio clock (SDL's disk driver) drives the shown frames.
add_executable(kiosk_playback_tests live_playback_test.cpp)
target_link_libraries(kiosk_playback_tests PRIVATE kiosk_playback GTest::gtest_main likeness_warnings)
target_compile_definitions(kiosk_playback_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(kiosk_playback_tests LABELS vulkan window RESOURCE_LOCK x_display
                        ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
