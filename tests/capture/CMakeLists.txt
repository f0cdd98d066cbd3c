# avatar_capture tests. Unit tests use planted data only; the data tests track shared GRID s1
# clips (../shared/data/grid-s1: they FAIL when it is missing) and compare with dlib's own
# shape predictor, so they need dlib's headers too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DLIB REQUIRED IMPORTED_TARGET dlib-1)
find_package(OpenCV REQUIRED COMPONENTS videoio)

add_executable(capture_unit_tests
  grid_corpus_test.cpp
  clip_track_test.cpp
  face_measures_test.cpp
  track_file_test.cpp
  lost_rule_test.cpp)
target_link_libraries(capture_unit_tests PRIVATE avatar_capture GTest::gtest_main likeness_warnings)
target_compile_definitions(capture_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(capture_unit_tests LABELS unit cpu)

add_executable(capture_data_tests
  tracking_test.cpp
  lost_rule_video_test.cpp
  shape_model_test.cpp
  dataset_test.cpp)
target_link_libraries(capture_data_tests PRIVATE
  avatar_capture PkgConfig::DLIB ${OpenCV_LIBS} GTest::gtest_main likeness_warnings)
target_compile_definitions(capture_data_tests PRIVATE ${LIKENESS_TEST_DEFINES}
  LIKENESS_GRID_S1_DIR="${PROJECT_SOURCE_DIR}/../shared/data/grid-s1")
# shape_model_test.cpp runs dlib's header-only predictor and detector: optimise it like the library.
set_source_files_properties(shape_model_test.cpp PROPERTIES COMPILE_OPTIONS "-O2")
get_target_property(_dlib_includes PkgConfig::DLIB INTERFACE_INCLUDE_DIRECTORIES)
if(_dlib_includes)
  target_include_directories(capture_data_tests SYSTEM PRIVATE ${_dlib_includes})
endif()
# Discovery only lists the tests (nothing is tracked), well inside the helper's 60 s timeout.
likeness_discover_tests(capture_data_tests LABELS cpu data)
