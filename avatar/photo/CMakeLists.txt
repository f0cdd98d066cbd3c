# photo: the avatar from one photograph (paper, section 5): photo loading, face detection, the
# 38 feature points, the thin-plate fit of the prototype, motion transfer, the whole-image
# extension, eyes, mouth interior and the avatar package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DLIB REQUIRED IMPORTED_TARGET dlib-1)

add_library(avatar_photo
  photo_file.cpp
  feature_points.cpp
  face_detection.cpp
  face_fit.cpp
  image_extension.cpp
  avatar_package.cpp
  iris_hough.cpp
  texture_synthesis.cpp
  eyes.cpp
  mouth_interior.cpp
  build_avatar.cpp)
target_link_libraries(avatar_photo
  PUBLIC avatar_common avatar_mesh avatar_motion avatar_capture Eigen3::Eigen
  PRIVATE PkgConfig::DLIB ${DLIB_LDFLAGS_OTHER} ${OpenCV_LIBS} likeness_warnings)
# dlib's detector is a header template: without optimisation a Debug build detects many times slower.
# Texture synthesis and the Hough accumulator are tight loops the tests run in Debug builds.
set_source_files_properties(face_detection.cpp texture_synthesis.cpp iris_hough.cpp PROPERTIES COMPILE_OPTIONS "-O2")
get_target_property(_photo_dlib_includes PkgConfig::DLIB INTERFACE_INCLUDE_DIRECTORIES)
if(_photo_dlib_includes)
  target_include_directories(avatar_photo SYSTEM PRIVATE ${_photo_dlib_includes})
endif()
