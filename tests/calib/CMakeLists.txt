# calib: geometry, Gray code and decoder, the simulated rig and its thresholds (docs/calibration.md).
add_executable(calib_unit_tests geometry_test.cpp gray_code_test.cpp calibration_file_test.cpp manual_solve_test.cpp
  surface_export_test.cpp)
target_link_libraries(calib_unit_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_unit_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_unit_tests LABELS unit cpu)

# Not `unit` (ASan + LeakSanitizer): it runs OpenCV's video backends, not checked under the sanitizer.
add_executable(calib_camera_tests camera_capture_test.cpp)
target_link_libraries(calib_camera_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_camera_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_camera_tests LABELS cpu)

add_executable(calib_sim_tests simulated_rig_test.cpp)
target_link_libraries(calib_sim_tests PRIVATE calib GTest::gtest_main likeness_warnings)
target_compile_definitions(calib_sim_tests PRIVATE ${LIKENESS_TEST_DEFINES})
likeness_discover_tests(calib_sim_tests LABELS cpu)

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
