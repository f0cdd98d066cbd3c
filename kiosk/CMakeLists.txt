# kiosk: the product a venue runs. app/ glues the avatar's files to the engine; cli/ is the
# `likeness` program; window/ holds the GLFW window and swapchain presenter.
add_library(likeness_app app/scene.cpp app/avatar_scene.cpp app/prototype_avatar.cpp)
target_sources(likeness_app PRIVATE app/face_space_projection.cpp)  # the avatar through the projector warp
target_include_directories(likeness_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(likeness_app PUBLIC engine avatar_mesh avatar_motion avatar_common avatar_synth PRIVATE likeness_warnings)

# What the avatar says, from text or from a recording (app/utterance.h).
add_library(likeness_utterance app/utterance.cpp)
target_include_directories(likeness_utterance PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(likeness_utterance PUBLIC avatar_audio avatar_speech avatar_speech_espeak
                      PRIVATE avatar_speech_sphinx likeness_warnings)

# The photo avatar package as the renderer's parts (app/photo_avatar.h).
add_library(likeness_photo_app app/photo_avatar.cpp)
target_link_libraries(likeness_photo_app PUBLIC likeness_app avatar_photo PRIVATE likeness_warnings)

add_executable(likeness cli/main.cpp cli/cmd_info.cpp cli/cmd_render.cpp cli/cmd_train.cpp cli/cmd_plot.cpp)
target_link_libraries(likeness PRIVATE likeness_app avatar_train avatar_synth CLI11::CLI11 likeness_warnings)
set_target_properties(likeness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# likeness calib (calib/): projector calibration for the engraved glass face.
target_sources(likeness PRIVATE cli/cmd_calib.cpp)
target_sources(likeness PRIVATE cli/cmd_calib_intrinsics.cpp)
target_sources(likeness PRIVATE cli/cmd_calib_camera_pose.cpp)  # calib camera-pose: the camera's model from clicks
# likeness project: the avatar through the warp map onto the glass face (needs calib/ and the photo avatar).
target_sources(likeness PRIVATE cli/cmd_project.cpp)
target_link_libraries(likeness PRIVATE calib)
target_link_libraries(likeness PRIVATE calib_engine)  # calib simulate / capture --simulated: the camera view through the engine
# likeness eval (avatar/eval): synthesized motion against the real video of the same sentence.
target_sources(likeness PRIVATE cli/cmd_eval.cpp)
target_link_libraries(likeness PRIVATE avatar_eval)
# likeness synth: text (eSpeak NG) or recorded speech (PocketSphinx) to a motion track.
target_sources(likeness PRIVATE cli/cmd_synth.cpp cli/utterance_options.cpp)
target_link_libraries(likeness PRIVATE likeness_utterance)
# likeness say: an avatar package speaking, to MP4 / PNG frames (media/) or a window.
target_sources(likeness PRIVATE cli/cmd_say.cpp)
target_link_libraries(likeness PRIVATE likeness_photo_app kiosk_media kiosk_playback)
# likeness build (avatar/photo); it finds the bundled default photo in the source tree.
target_sources(likeness PRIVATE cli/cmd_build.cpp)
target_link_libraries(likeness PRIVATE avatar_photo)
set_property(SOURCE cli/cmd_build.cpp APPEND PROPERTY COMPILE_DEFINITIONS LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# window/: GLFW window, swapchain presenter, X11 screenshots (for the window tests).
find_package(X11 REQUIRED)
if(NOT X11_Xrandr_FOUND)
  # glfw3native.h (for the X11 window handle) includes X11/extensions/Xrandr.h.
  message(FATAL_ERROR "kiosk/window needs the Xrandr headers: apt-get install libxrandr-dev")
endif()
add_library(kiosk_window
  window/glfw_window.cpp
  window/letterbox.cpp
  window/swapchain.cpp
  window/swapchain_presenter.cpp
  window/x11_screenshot.cpp)
target_include_directories(kiosk_window PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_window PUBLIC engine avatar_common glfw PRIVATE X11::X11 likeness_warnings)

# media/: video files (H.264 + AAC in MP4) through FFmpeg's libraries.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG_ENCODE REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
add_library(kiosk_media media/mp4_writer.cpp media/rgba_to_yuv.cpp media/audio_player.cpp)
target_include_directories(kiosk_media PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_media PUBLIC avatar_common PRIVATE PkgConfig::FFMPEG_ENCODE PkgConfig::SDL2 likeness_warnings)

# playback/: an avatar speaking live in a window, driven by the audio clock.
add_library(kiosk_playback playback/live_playback.cpp)
target_sources(kiosk_playback PRIVATE playback/clocked_playback.cpp)  # the audio-clocked loop, also for likeness project --window
target_include_directories(kiosk_playback PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_playback PUBLIC likeness_app kiosk_window avatar_audio PRIVATE kiosk_media glfw likeness_warnings)

# ui/: the interactive tools' windows (CPU-drawn canvas presented through the swapchain) and
# their window-free editing logic (points editor, calibration windows).
add_library(kiosk_ui ui/canvas_window.cpp ui/points_editor.cpp ui/landmark_editor.cpp ui/capture_solve.cpp
  ui/overlay_drawing.cpp)
target_include_directories(kiosk_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kiosk_ui PUBLIC kiosk_window avatar_photo avatar_mesh calib ${OpenCV_LIBS} PRIVATE glfw likeness_warnings)
# likeness points: the feature-point editor for `likeness build --points`; likeness calib
# manual-window and capture: the calibration windows on the projector's monitor.
target_sources(likeness PRIVATE cli/cmd_points.cpp cli/cmd_calib_window.cpp)
target_link_libraries(likeness PRIVATE kiosk_ui)
