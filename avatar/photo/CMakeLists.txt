# photo: the avatar from one photograph (paper, section 5): photo loading, face detection, the
# 38 feature points, the thin-plate fit of the prototype, motion transfer, the whole-image
# extension, eyes, mouth interior and the avatar package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(DLIB REQUIRED IMPORTED_TARGET dlib-1)
get_target_property(_photo_dlib_includes PkgConfig::DLIB INTERFACE_INCLUDE_DIRECTORIES)

# dlib's frontal face detector, decoded once at build time into a plain serialisation compiled
# into the library (frontal_detector_embed.cpp: dlib decodes it in 0.75 s on every run otherwise).
# A build tool, not shipped: optimised (dlib's decoder is slow unoptimised) and without the
# sanitizers of a sanitized build (they would check dlib's decoder, not our code, and abort the build).
add_executable(frontal_detector_embed frontal_detector_embed.cpp)
target_link_libraries(frontal_detector_embed PRIVATE PkgConfig::DLIB ${DLIB_LDFLAGS_OTHER} likeness_warnings)
target_compile_options(frontal_detector_embed PRIVATE -O2 -fno-sanitize=all)
target_link_options(frontal_detector_embed PRIVATE -fno-sanitize=all)
if(_photo_dlib_includes)
  target_include_directories(frontal_detector_embed SYSTEM PRIVATE ${_photo_dlib_includes})
endif()
set(_photo_detector_source ${CMAKE_CURRENT_BINARY_DIR}/frontal_detector_data.cpp)
add_custom_command(
  OUTPUT ${_photo_detector_source}
  COMMAND $<TARGET_FILE:frontal_detector_embed> ${_photo_detector_source}
  DEPENDS frontal_detector_embed
  COMMENT "Embedding dlib's frontal face detector (decoded once)"
  VERBATIM)

add_library(avatar_photo
  photo_file.cpp
  feature_points.cpp
  frontal_detector.cpp
  ${_photo_detector_source}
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
set_source_files_properties(face_detection.cpp frontal_detector.cpp texture_synthesis.cpp iris_hough.cpp PROPERTIES COMPILE_OPTIONS "-O2")
if(_photo_dlib_includes)
  target_include_directories(avatar_photo SYSTEM PRIVATE ${_photo_dlib_includes})
endif()
