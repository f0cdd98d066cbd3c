# avatar/photo: the fit, the motion transfer, eyes, the package (planted truth, synthetic images).
add_executable(photo_tests warp_transfer_test.cpp eyes_test.cpp package_test.cpp)
target_compile_definitions(photo_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(photo_tests PRIVATE avatar_photo GTest::gtest_main likeness_warnings)
likeness_discover_tests(photo_tests LABELS unit cpu)
