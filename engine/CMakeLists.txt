# engine: Vulkan only. No window system, no vision, no speech (see docs/architecture.md).
add_library(engine
  vk_check.cpp
  context.cpp
  memory.cpp
  resources.cpp
  frames.cpp
  upload.cpp
  pipeline.cpp
  rendering_begin.cpp
  image_transfers.cpp
  camera.cpp
  motion_model_data.cpp
  motion_pass.cpp
  face_bounds.cpp
  face_renderer.cpp
  offscreen_presenter.cpp
  # the avatar's frame (docs/architecture.md, "The avatar's frame")
  mesh_pipeline.cpp
  photo_framing.cpp
  eyeball_pass.cpp
  mouth_pass.cpp
  composite_pass.cpp
  fxaa_pass.cpp
  avatar_renderer.cpp)
# the projector warp pass (calib's warp map -> projector image)
target_sources(engine PRIVATE warp_pass.cpp)
# the simulated calibration camera's view (calib/sim_rig_engine: which projector pixel lights each camera pixel)
target_sources(engine PRIVATE camera_view_pass.cpp)
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(engine PUBLIC Vulkan::Vulkan glm::glm likeness_shaders PRIVATE Eigen3::Eigen likeness_warnings)
