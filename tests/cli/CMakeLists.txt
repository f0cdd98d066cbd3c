# End-to-end tests of the likeness program: bad input gets a clear message and exit status 1.
set(likeness $<TARGET_FILE:likeness>)
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
set(out ${PROJECT_BINARY_DIR}/test-output/cli)

function(likeness_cli_failure name regex)
  add_test(NAME cli.${name} COMMAND ${expect} "${regex}" -- ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli")
endfunction()

likeness_cli_failure(missing_icd "no Vulkan (driver|device)"
  env VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json ${likeness} info)
likeness_cli_failure(no_matching_device "no usable Vulkan device matches.*no-such-gpu"
  env LIKENESS_DEVICE=no-such-gpu ${likeness} info)
likeness_cli_failure(missing_texture "cannot read '/nonexistent/texture.png'"
  ${likeness} render --texture /nonexistent/texture.png -o ${out}/x.png)
likeness_cli_failure(texture_not_an_image "not_an_image.png.*not an image"
  ${likeness} render --texture ${inputs}/not_an_image.png -o ${out}/x.png)
likeness_cli_failure(texture_truncated "truncated.png.*(not an image|truncated)"
  ${likeness} render --texture ${inputs}/truncated.png -o ${out}/x.png)
likeness_cli_failure(mesh_index_out_of_range "index_out_of_range.mesh:8:.*out of range"
  ${likeness} render --mesh ${inputs}/index_out_of_range.mesh -o ${out}/x.png)
likeness_cli_failure(mesh_truncated "truncated.mesh.*(truncated|ends)"
  ${likeness} render --mesh ${inputs}/truncated.mesh -o ${out}/x.png)
likeness_cli_failure(basis_for_another_mesh "basis has 3 vertices but the mesh has 468"
  ${likeness} render --basis ${inputs}/three_vertex.basis -o ${out}/x.png)
likeness_cli_failure(alphas_without_basis "2 alphas given but the basis has 0 modes"
  ${likeness} render --alphas 0.1,0.2 -o ${out}/x.png)
likeness_cli_failure(output_directory_not_writable "cannot (write|create)"
  ${likeness} render --width 32 --height 32 -o /proc/likeness-test/x.png)

add_test(NAME cli.keeps_existing_output
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/keeps_existing_output.sh ${likeness} ${out}/keep)
add_test(NAME cli.help COMMAND sh -c "${likeness} --help && ${likeness} info --help && ${likeness} render --help")
add_test(NAME cli.info COMMAND ${likeness} info)
set_tests_properties(cli.info PROPERTIES PASS_REGULAR_EXPRESSION "device: +llvmpipe.*vulkan api: +1\\.3")
set_tests_properties(cli.keeps_existing_output cli.help cli.info PROPERTIES LABELS "cli")

add_test(NAME cli.train_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_end_to_end.sh ${likeness} ${PROJECT_SOURCE_DIR}/../shared/data/grid-s1
          ${out}/train)
set_tests_properties(cli.train_end_to_end PROPERTIES LABELS "cli;data" TIMEOUT 600)

# likeness synth and plot: text and recorded speech to a motion track, and its picture.
add_test(NAME cli.synth_end_to_end COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/synth_end_to_end.sh ${likeness} ${out}/synth)
set_tests_properties(cli.synth_end_to_end PROPERTIES LABELS "cli" TIMEOUT 300)
likeness_cli_failure(synth_nothing_given "nothing to say" ${likeness} synth -o ${out}/x.motion)
likeness_cli_failure(synth_model_missing "/nonexistent/models/hmm_tied.txt"
  ${likeness} synth --text hello --model /nonexistent/models -o ${out}/x.motion)
likeness_cli_failure(plot_corrupt_track "three_vertex.basis:1:.*likeness-motion"
  ${likeness} plot ${inputs}/three_vertex.basis -o ${out}/x.png)

# likeness say end to end: the MP4's frames, audio and mouth motion against the motion track.
find_package(PkgConfig REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS videoio imgproc)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(FFMPEG_PROBE REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
add_executable(say_sync_tests say_sync_test.cpp)
target_include_directories(say_sync_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(say_sync_tests PRIVATE avatar_train avatar_synth PkgConfig::FFMPEG_PROBE opencv_videoio
                      opencv_imgproc nlohmann_json::nlohmann_json GTest::gtest_main likeness_warnings)
target_compile_definitions(say_sync_tests PRIVATE ${LIKENESS_TEST_DEFINES} LIKENESS_BINARY="$<TARGET_FILE:likeness>")
add_dependencies(say_sync_tests likeness)
likeness_discover_tests(say_sync_tests LABELS cli vulkan ENVIRONMENT "${LIKENESS_VULKAN_TEST_ENV}")
likeness_cli_failure(say_nowhere_to_write "nowhere to put the result" ${likeness} say --avatar ${inputs} --text hi)
likeness_cli_failure(say_not_an_avatar "cannot load avatar.*no avatar.txt"
  ${likeness} say --avatar ${inputs} --text hi -o ${out}/x.mp4)
