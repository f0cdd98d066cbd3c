find_package(GTest REQUIRED)
include(GoogleTest)

# Tests find their inputs (golden images, committed models) through these absolute paths and
# write their outputs (actual and diff images) under the build tree.
set(LIKENESS_TEST_DEFINES
  LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LIKENESS_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output")

# LeakSanitizer stays on for CPU-only tests. Vulkan tests turn it off: a module the driver
# unloads at exit reports a small leak from an unknown module (seen: 19 bytes, lavapipe, Mesa
# 22.3.6), which no suppression can name.
set(LIKENESS_VULKAN_TEST_ENV "")
if(LIKENESS_SANITIZE)
  set(LIKENESS_VULKAN_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# gtest_discover_tests (CMake 3.25) flattens list-valued PROPERTIES: LABELS "vulkan;window"
# arrives as LABELS=vulkan plus a stray property. So the tests are discovered plainly and a
# script run after discovery sets the properties on the listed tests, each value quoted.
function(likeness_discover_tests target)
  cmake_parse_arguments(ARG "" "RESOURCE_LOCK;ENVIRONMENT" "LABELS" ${ARGN})
  gtest_discover_tests(${target} TEST_LIST ${target}_tests DISCOVERY_TIMEOUT 60)
  # The sanitizer run of ./run test builds only these (target unit_tests), not the CLI and the
  # vulkan/golden/window/data test programs it would never run.
  if("unit" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY LIKENESS_UNIT_TEST_TARGETS ${target})
  endif()
  set(properties "LABELS \"${ARG_LABELS}\"")
  if(ARG_RESOURCE_LOCK)
    string(APPEND properties " RESOURCE_LOCK \"${ARG_RESOURCE_LOCK}\"")
  endif()
  if(ARG_ENVIRONMENT)
    string(APPEND properties " ENVIRONMENT \"${ARG_ENVIRONMENT}\"")
  endif()
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake)
  file(WRITE ${script}
    "if(${target}_tests)\n"
    "  set_tests_properties(\${${target}_tests} PROPERTIES ${properties})\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

add_library(likeness_test_support STATIC support/vulkan_test.cpp support/golden.cpp)
target_include_directories(likeness_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(likeness_test_support PUBLIC engine avatar_common GTest::gtest)
target_compile_definitions(likeness_test_support PUBLIC ${LIKENESS_TEST_DEFINES})
# The default photo avatar for the golden tests that render it; apart from likeness_test_support
# so that the unit tests do not link dlib and the photo pipeline.
add_library(likeness_default_photo_avatar STATIC support/default_photo_avatar.cpp)
target_link_libraries(likeness_default_photo_avatar PUBLIC likeness_test_support avatar_photo avatar_capture
                      PRIVATE likeness_warnings)

# The header-only error-expectation helper (support/expect_error.h), shown to fail when it should.
add_executable(support_tests support/expect_error_test.cpp)
target_link_libraries(support_tests PRIVATE avatar_common GTest::gtest_main likeness_warnings)
target_include_directories(support_tests PRIVATE ${PROJECT_SOURCE_DIR})
likeness_discover_tests(support_tests LABELS unit cpu)

add_subdirectory(engine)
add_subdirectory(avatar)
add_subdirectory(render)
add_subdirectory(hmm)
add_subdirectory(motion)
add_subdirectory(capture)
add_subdirectory(audio)
add_subdirectory(speech)
add_subdirectory(train)
add_subdirectory(kiosk)
add_subdirectory(cli)
add_subdirectory(synth)
add_subdirectory(eval)
add_subdirectory(calib)
add_subdirectory(photo)
add_subdirectory(ui)

# Every executable holding `unit` tests, for builds that run only those (the ASan preset).
get_property(likeness_unit_test_targets GLOBAL PROPERTY LIKENESS_UNIT_TEST_TARGETS)
add_custom_target(unit_tests)
add_dependencies(unit_tests ${likeness_unit_test_targets})
