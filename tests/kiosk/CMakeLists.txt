# gtest_discover_tests (CMake 3.25) flattens list-valued PROPERTIES: LABELS "vulkan;window"
# arrives as LABELS=vulkan plus a stray property. So the tests are discovered plainly and a
# script run after discovery sets the properties on the listed tests, each value quoted.
function(likeness_discover_tests target)
  cmake_parse_arguments(ARG "" "RESOURCE_LOCK;ENVIRONMENT" "LABELS" ${ARGN})
  gtest_discover_tests(${target} TEST_LIST ${target}_tests DISCOVERY_TIMEOUT 60)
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

# kiosk/window without a display: the letterbox arithmetic.
add_executable(kiosk_window_unit_tests letterbox_test.cpp)
target_link_libraries(kiosk_window_unit_tests PRIVATE kiosk_window GTest::gtest_main likeness_warnings)
likeness_discover_tests(kiosk_window_unit_tests LABELS unit)

# kiosk/window on an X display (CI: Xvfb, DISPLAY set by ./run test). One window test at a
# time per display: a screenshot of a window covered by another test's window would be wrong.
add_executable(kiosk_window_tests window_test.cpp window_harness.cpp)
target_link_libraries(kiosk_window_tests PRIVATE likeness_test_support kiosk_window likeness_app glfw
                      GTest::gtest_main likeness_warnings)
# LIKENESS_VULKAN_TEST_ENV (tests/CMakeLists.txt): no LeakSanitizer under lavapipe.
likeness_discover_tests(kiosk_window_tests LABELS vulkan window RESOURCE_LOCK x_display
                        ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
