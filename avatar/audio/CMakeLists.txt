# Audio files in and out through FFmpeg's libraries (audio_file.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswresample libavutil)
add_library(avatar_audio audio_file.cpp)
target_link_libraries(avatar_audio PUBLIC avatar_common PRIVATE PkgConfig::LIBAV likeness_warnings)
