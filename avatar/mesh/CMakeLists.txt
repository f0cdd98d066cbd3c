add_library(avatar_mesh mesh.cpp mesh_ops.cpp prototype_face.cpp)
target_link_libraries(avatar_mesh PUBLIC avatar_common glm::glm PRIVATE likeness_warnings)
target_compile_definitions(avatar_mesh PRIVATE LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
