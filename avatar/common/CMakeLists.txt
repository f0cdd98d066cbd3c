add_library(avatar_common atomic_file.cpp image_io.cpp word_line_reader.cpp text_line_reader.cpp plot.cpp order_statistics.cpp)
target_include_directories(avatar_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avatar_common PUBLIC ${OpenCV_LIBS} PRIVATE likeness_warnings)
target_include_directories(avatar_common SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
