# calib: geometry, Gray code and decoder, the simulated rig and its thresholds (docs/calibration.md).
add_executable(calib_unit_tests geometry_test.cpp gray_code_test.cpp calibration_file_test.cpp manual_solve_test.cpp
  surface_export_test.cpp lens_distortion_test.cpp)
target_link_libraries(calib_unit_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_unit_tests LABELS unit cpu)

# Not `unit` (ASan + LeakSanitizer): it runs OpenCV's video backends, not checked under the sanitizer.
add_executable(calib_camera_tests camera_capture_test.cpp)
target_link_libraries(calib_camera_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_camera_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_camera_tests LABELS cpu)

# A projector with lens distortion: the bench recovers it, the loop meets the nominal thresholds
# with it known and misses them as a pinhole, the warp lands true (CPU, about 20 s debug).
add_executable(calib_distortion_tests distorted_rig_test.cpp)
target_link_libraries(calib_distortion_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_distortion_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_distortion_tests LABELS cpu)

add_executable(calib_sim_tests simulated_rig_test.cpp)
target_link_libraries(calib_sim_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_sim_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_sim_tests LABELS cpu)

# calib camera-pose: the simulated camera recovered from noisy clicks, its file through the
# capture and verify paths, refusals, the command on files, the manual window's editor on a camera
# frame (CPU, about 6 s debug).
add_executable(calib_camera_pose_tests camera_pose_test.cpp)
target_link_libraries(calib_camera_pose_tests PRIVATE calib kiosk_ui GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_camera_pose_tests PRIVATE ${LIKENESS_TEST_DEFINES} LIKENESS_BINARY="$<TARGET_FILE:likeness>")
add_dependencies(calib_camera_pose_tests likeness)
likeness_discover_tests(calib_camera_pose_tests LABELS cpu cli)
# calib manual-window --camera-image on the X display (xdotool): Enter accepts the loaded clicks.
add_executable(calib_camera_window_tests camera_pose_window_test.cpp)
target_compile_definitions(calib_camera_window_tests PRIVATE ${LIKENESS_TEST_DEFINES} LIKENESS_BINARY="$<TARGET_FILE:likeness>")
target_link_libraries(calib_camera_window_tests PRIVATE calib GTest::gtest_main likeness_warnings)
add_dependencies(calib_camera_window_tests likeness)
likeness_discover_tests(calib_camera_window_tests LABELS cli window RESOURCE_LOCK x_display
                        ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

add_executable(calib_warp_tests warp_pass_test.cpp)
target_link_libraries(calib_warp_tests PRIVATE calib likeness_test_support GTest::gtest_main likeness_warnings)
likeness_discover_tests(calib_warp_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# likeness calib on the command line: the simulate loop's JSON keys, and bad input.
set(likeness $<TARGET_FILE:likeness>)
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.sh)
set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
set(out ${PROJECT_BINARY_DIR}/test-output/calib-cli)
function(calib_cli_failure name regex)
  add_test(NAME cli.calib_${name} COMMAND ${expect} "${regex}" -- ${ARGN})
  set_tests_properties(cli.calib_${name} PROPERTIES LABELS "cli")
endfunction()
calib_cli_failure(unknown_preset "unknown simulation preset 'gentle'" ${likeness} calib simulate --preset gentle)
calib_cli_failure(truncated_calibration "truncated_calibration.json: not a calibration file"
  ${likeness} calib verify --calibration ${inputs}/truncated_calibration.json -o ${out}/v.png)
calib_cli_failure(too_few_landmarks "too few points: 3 correspondences"
  ${likeness} calib manual --landmarks ${inputs}/three_landmarks.txt -o ${out}/manual.json)
calib_cli_failure(missing_calibration "cannot read"
  ${likeness} calib verify --calibration ${inputs}/no_such_file.json -o ${out}/v.png)
add_test(NAME cli.calib_simulate_json
  COMMAND sh -c "mkdir -p ${out} && ${likeness} calib simulate --preset nominal --json ${out}/nominal.json --out ${out}/sim && for k in decode_valid gross_errors corr_rms_px reproj_rms_px misreg_px '\"quality\": \"good\"'; do grep -q \"$k\" ${out}/nominal.json || { echo missing $k; exit 1; }; done && ${likeness} calib verify --calibration ${out}/sim/calibration.json -o ${out}/verify.png --simulated nominal && ${likeness} calib export-surface --out ${out}/surface --spacing 2")
add_test(NAME cli.calib_help COMMAND sh -c "${likeness} calib --help && ${likeness} calib simulate --help && ${likeness} calib verify --help && ${likeness} calib manual --help && ${likeness} calib export-surface --help")
set_tests_properties(cli.calib_simulate_json cli.calib_help PROPERTIES LABELS "cli")

# Projector intrinsics (Moreno-Taubin) on the simulated checkerboard bench: about 10 s debug.
add_executable(calib_intrinsics_tests projector_intrinsics_test.cpp)
target_link_libraries(calib_intrinsics_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_intrinsics_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_intrinsics_tests LABELS cpu)

# The animated avatar in face space through the warp map: dots land where the true projector puts them;
# the eyeballs follow the gaze and the mouth interior shows through the opened lips there.
add_executable(calib_projection_tests face_space_projection_test.cpp face_space_eyes_mouth_test.cpp)
target_link_libraries(calib_projection_tests PRIVATE calib likeness_app likeness_test_support GTest::gtest_main likeness_warnings)
likeness_discover_tests(calib_projection_tests LABELS vulkan golden ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# likeness calib intrinsics / project on the command line: the simulated bench written as a
# folder of frames and calibrated again from it, the file reused by the face solve, bad input.
calib_cli_failure(intrinsics_too_few_poses "2 usable board poses, need at least 3"
  ${likeness} calib intrinsics --simulate nominal --poses 2 -o ${out}/few.intrinsics)
calib_cli_failure(intrinsics_truncated "truncated.intrinsics: not a projector intrinsics file"
  ${likeness} calib simulate --intrinsics ${inputs}/truncated.intrinsics)
calib_cli_failure(intrinsics_no_source "give --simulate PRESET or --frames FOLDER"
  ${likeness} calib intrinsics -o ${out}/none.intrinsics)
add_test(NAME cli.calib_intrinsics_simulate_and_frames
  COMMAND sh -c "mkdir -p ${out} && rm -rf ${out}/bench && ${likeness} calib intrinsics --simulate nominal --poses 8 --save-frames ${out}/bench -o ${out}/sim.intrinsics && ${likeness} calib intrinsics --frames ${out}/bench --board 8x5 --square 15.6 --projector 640x400 -o ${out}/frames.intrinsics && grep -q likeness-projector-intrinsics ${out}/frames.intrinsics && ${likeness} calib simulate --intrinsics ${out}/frames.intrinsics --json ${out}/with_intrinsics.json && grep -q '\"quality\": \"good\"' ${out}/with_intrinsics.json")
add_test(NAME cli.calib_project
  COMMAND sh -c "mkdir -p ${out} && ${likeness} calib simulate --preset noise-free --out ${out}/proj-sim && ${likeness} project --calibration ${out}/proj-sim/calibration.json --warp ${out}/proj-sim/warp.warp -o ${out}/projected.png --alphas 1.0 && test -s ${out}/projected.png")
calib_cli_failure(project_wrong_warp "the warp map is 16x16"
  ${likeness} project --calibration ${out}/proj-sim/calibration.json --warp ${inputs}/tiny.warp -o ${out}/never.png)
set_tests_properties(cli.calib_intrinsics_simulate_and_frames cli.calib_project PROPERTIES LABELS "cli")
# A distorted projector end to end: the bench solves its lens (--distortion), the face loop on the
# same lens meets the thresholds with that file; a lens that folds over the image, or a malformed
# one, is refused naming it.
add_test(NAME cli.calib_distorted_projector
  COMMAND sh -c "mkdir -p ${out} && ${likeness} calib intrinsics --simulate nominal --projector-distortion barrel --distortion -o ${out}/barrel.intrinsics && ${likeness} calib simulate --renderer cpu --projector-distortion barrel --intrinsics ${out}/barrel.intrinsics --json ${out}/barrel.json && grep -q '\"quality\": \"good\"' ${out}/barrel.json")
set_tests_properties(cli.calib_distorted_projector PROPERTIES LABELS "cli")
calib_cli_failure(folding_projector_distortion "simulated rig: the lens distortion folds"
  ${likeness} calib simulate --renderer cpu --projector-distortion=-10,0,0,0)
calib_cli_failure(malformed_projector_distortion "distortion '0.1,x' is not k1,k2,p1,p2"
  ${likeness} calib simulate --renderer cpu --projector-distortion 0.1,x)
set_tests_properties(cli.calib_project_wrong_warp PROPERTIES DEPENDS cli.calib_project)
# On the X display (./run test sets DISPLAY): the projection shown live in a window for a second.
add_test(NAME cli.calib_project_window
  COMMAND sh -c "${likeness} project --calibration ${out}/proj-sim/calibration.json --warp ${out}/proj-sim/warp.warp --window --seconds 1 --alphas 0.5 | grep -Eq 'window: [1-9][0-9]* frames presented'")
set_tests_properties(cli.calib_project_window PROPERTIES LABELS "cli;window" RESOURCE_LOCK x_display DEPENDS cli.calib_project)

# The simulated camera through the engine (calib/sim_rig_engine): the same geometry as the CPU
# reference within what per-vertex refraction gives, a moved camera does not, nominal thresholds;
# calib verify's camera measurement on the simulated camera's frames.
add_executable(calib_engine_tests sim_rig_engine_test.cpp verify_crosses_test.cpp)
target_link_libraries(calib_engine_tests PRIVATE calib_engine likeness_test_support GTest::gtest_main likeness_warnings)
likeness_discover_tests(calib_engine_tests LABELS vulkan ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")

# The simulate loop's renderers on the command line; verify with a camera (a missing one is a
# clear error and nothing is written) and on a window; project speaking in its window (SDL's disk
# audio driver: the audio clock; an unknown driver: the wall clock with a warning).
calib_cli_failure(unknown_renderer "unknown renderer 'gpu' \\(cpu, engine\\)" ${likeness} calib simulate --renderer gpu)
calib_cli_failure(capture_unknown_renderer "unknown renderer 'gpu'"
  ${likeness} calib capture --camera /nonexistent.avi --simulated nominal --renderer gpu --out ${out}/never)
add_test(NAME cli.calib_simulate_cpu_renderer
  COMMAND sh -c "mkdir -p ${out} && ${likeness} calib simulate --renderer cpu --json ${out}/cpu.json && grep -q '\"renderer\": \"cpu\"' ${out}/cpu.json && grep -q '\"quality\": \"good\"' ${out}/cpu.json")
add_test(NAME cli.calib_verify_missing_camera
  COMMAND sh -c "rm -f ${out}/never_verify.png && ${expect} \"no camera at '99'\" -- ${likeness} calib verify --calibration ${out}/sim/calibration.json -o ${out}/never_verify.png --window --camera 99 --simulated nominal && test ! -e ${out}/never_verify.png")
calib_cli_failure(verify_camera_without_model "the camera's model is needed"
  ${likeness} calib verify --calibration ${out}/sim/calibration.json -o ${out}/v.png --window --camera 0)
set_tests_properties(cli.calib_simulate_cpu_renderer cli.calib_verify_missing_camera PROPERTIES LABELS "cli")
set_tests_properties(cli.calib_verify_missing_camera cli.calib_verify_camera_without_model PROPERTIES
  DEPENDS cli.calib_simulate_json)
add_test(NAME cli.calib_verify_window
  COMMAND sh -c "${likeness} calib verify --calibration ${out}/sim/calibration.json -o ${out}/verify_window.png --window --windowed --seconds 1 | grep -Eq 'window: [1-9][0-9]* frames presented' && test -s ${out}/verify_window.png")
add_test(NAME cli.calib_project_window_speaks
  COMMAND sh -c "${likeness} project --calibration ${out}/proj-sim/calibration.json --warp ${out}/proj-sim/warp.warp --text 'Hello there' --window | grep -Eq 'spoke [0-9.]+ s in the window: [1-9][0-9]* of the track.s [0-9]+ frames shown, audio clock' && test -s ${out}/project_audio.raw")
set_tests_properties(cli.calib_project_window_speaks PROPERTIES ENVIRONMENT "SDL_AUDIODRIVER=disk;SDL_DISKAUDIOFILE=${out}/project_audio.raw")
add_test(NAME cli.calib_project_window_no_audio_device
  COMMAND sh -c "${likeness} project --calibration ${out}/proj-sim/calibration.json --warp ${out}/proj-sim/warp.warp --text 'Hello' --window 2>&1 | tr '\\n' ' ' | grep -Eq 'warning: .*playing without sound.*wall clock'")
set_tests_properties(cli.calib_project_window_no_audio_device PROPERTIES ENVIRONMENT "SDL_AUDIODRIVER=no_such_driver")
set_tests_properties(cli.calib_verify_window cli.calib_project_window_speaks cli.calib_project_window_no_audio_device
  PROPERTIES LABELS "cli;window" RESOURCE_LOCK x_display)
set_tests_properties(cli.calib_verify_window PROPERTIES DEPENDS cli.calib_simulate_json)
set_tests_properties(cli.calib_project_window_speaks cli.calib_project_window_no_audio_device PROPERTIES DEPENDS cli.calib_project)

# calib verify --window --camera end to end: a recorded simulated camera, a calibration 1.5 px off.
add_executable(calib_verify_window_tests verify_camera_window_test.cpp)
target_compile_definitions(calib_verify_window_tests PRIVATE ${LIKENESS_TEST_DEFINES} LIKENESS_BINARY="$<TARGET_FILE:likeness>")
find_package(OpenCV REQUIRED COMPONENTS videoio)
target_link_libraries(calib_verify_window_tests PRIVATE calib_engine likeness_test_support opencv_videoio GTest::gtest_main
                      likeness_warnings)
add_dependencies(calib_verify_window_tests likeness)
likeness_discover_tests(calib_verify_window_tests LABELS vulkan window cli RESOURCE_LOCK x_display
                        ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
