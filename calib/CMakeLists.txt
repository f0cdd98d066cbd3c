# calib: projector-camera calibration for projecting the face onto a face engraved in a glass
# block. Pure C++ (OpenCV, Eigen); no window or Vulkan code (the warp pass lives in engine/).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio)
find_package(nlohmann_json 3 REQUIRED)
add_library(calib
  geometry.cpp
  refraction.cpp
  surface.cpp
  surface_view.cpp
  gray_code.cpp
  sim_rig.cpp
  decoder.cpp
  correspondences.cpp
  pose_solver.cpp
  quality.cpp
  simulate.cpp
  calibration_file.cpp
  warp_map.cpp
  pictures.cpp
  manual_solve.cpp
  camera_capture.cpp
  surface_export.cpp
  checkerboard.cpp
  intrinsics_sim.cpp
  projector_intrinsics.cpp
  intrinsics_file.cpp
  verify_crosses.cpp
  camera_pose.cpp)
target_include_directories(calib PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(calib SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(calib PUBLIC avatar_mesh avatar_common Eigen3::Eigen nlohmann_json::nlohmann_json ${OpenCV_LIBS}
                      PRIVATE likeness_warnings)
# The simulated rig, the decoder and the solver loop over every camera pixel; unoptimised they
# make a test run take tens of seconds, so they are optimised in every build type (debug info and
# assertions stay).
target_compile_options(calib PRIVATE -O2)

# The simulated rig's camera view through the engine (engine/camera_view_pass): a library of its
# own so calib itself stays free of Vulkan; the commands and the engine-renderer tests link it.
add_library(calib_engine sim_rig_engine.cpp)
target_link_libraries(calib_engine PUBLIC calib engine PRIVATE likeness_warnings)
target_compile_options(calib_engine PRIVATE -O2)
