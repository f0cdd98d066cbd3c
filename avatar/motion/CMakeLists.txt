add_library(avatar_motion basis_file.cpp shape_align.cpp pca.cpp tps.cpp)
target_link_libraries(avatar_motion PUBLIC avatar_common Eigen3::Eigen PRIVATE likeness_warnings)
