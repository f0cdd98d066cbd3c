add_executable(train_tests motion_stage_test.cpp)
target_compile_definitions(train_tests PRIVATE ${LIKENESS_TEST_DEFINES})
target_link_libraries(train_tests PRIVATE avatar_train GTest::gtest_main likeness_warnings)
likeness_discover_tests(train_tests LABELS unit cpu)
