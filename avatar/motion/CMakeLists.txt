add_library(avatar_motion basis_file.cpp shape_align.cpp pca.cpp tps.cpp landmark_map.cpp blink_shape.cpp)
target_link_libraries(avatar_motion PUBLIC avatar_common avatar_mesh Eigen3::Eigen PRIVATE likeness_warnings)
