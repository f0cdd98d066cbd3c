# kiosk: the product a venue runs. app/ glues the avatar's files to the engine; cli/ is the
# `likeness` program; window/ holds the GLFW window and swapchain presenter.
add_library(likeness_app app/scene.cpp)
target_include_directories(likeness_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(likeness_app PUBLIC engine avatar_mesh avatar_motion avatar_common PRIVATE likeness_warnings)

add_executable(likeness cli/main.cpp cli/cmd_info.cpp cli/cmd_render.cpp)
target_link_libraries(likeness PRIVATE likeness_app CLI11::CLI11 likeness_warnings)
set_target_properties(likeness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
