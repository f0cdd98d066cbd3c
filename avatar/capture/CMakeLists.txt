# Face tracking of the GRID clips (dlib HOG detector + 68-point shape predictor, OpenCV decoding),
# GRID corpus reading and the track file format. Needs Debian's libdlib-dev and libdlib-data.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DLIB REQUIRED IMPORTED_TARGET dlib-1)
find_package(OpenCV REQUIRED COMPONENTS videoio)

add_library(avatar_capture
  grid_corpus.cpp
  clip_track.cpp
  face_measures.cpp
  track_file.cpp
  shape_model.cpp
  lost_rule.cpp
  face_tracker.cpp
  dataset_tracker.cpp)
# dlib's pkg-config file lists BLAS, LAPACK and image libraries as full paths, which CMake turns
# into link options ahead of the objects; dlib's matrix headers call BLAS from our objects, so
# they are linked again as libraries, after them.
target_link_libraries(avatar_capture
  PUBLIC avatar_common
  PRIVATE PkgConfig::DLIB ${DLIB_LDFLAGS_OTHER} ${OpenCV_LIBS} Threads::Threads likeness_warnings)
# dlib's detector and predictor are header templates compiled into these files: without
# optimisation a Debug build tracks many times slower, too slow for the data tests.
set_source_files_properties(face_tracker.cpp shape_model.cpp PROPERTIES COMPILE_OPTIONS "-O2")
# dlib's and OpenCV's headers are third-party: SYSTEM, so -Wconversion and friends skip them.
get_target_property(_dlib_includes PkgConfig::DLIB INTERFACE_INCLUDE_DIRECTORIES)
if(_dlib_includes)
  target_include_directories(avatar_capture SYSTEM PRIVATE ${_dlib_includes})
endif()
target_include_directories(avatar_capture SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
