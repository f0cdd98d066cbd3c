# Google Benchmark programs (release builds): figures go to docs/performance.md with the machine.
find_package(benchmark REQUIRED)
add_executable(engine_bench engine_bench.cpp)
target_include_directories(engine_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(engine_bench PRIVATE likeness_app engine benchmark::benchmark likeness_warnings)
set_target_properties(engine_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(synth_bench synth_bench.cpp)
target_include_directories(synth_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(synth_bench PRIVATE avatar_synth avatar_speech_espeak avatar_train benchmark::benchmark likeness_warnings)
set_target_properties(synth_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The avatar's whole frame (eyeballs, mouth interior, face, composite); reads the committed basis.
add_executable(avatar_render_bench avatar_render_bench.cpp)
target_compile_definitions(avatar_render_bench PRIVATE LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(avatar_render_bench PRIVATE likeness_app likeness_photo_app benchmark::benchmark likeness_warnings)
set_target_properties(avatar_render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_executable(speech_bench speech_bench.cpp)
target_include_directories(speech_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(speech_bench PRIVATE LIKENESS_GRID_S1_DIR="${PROJECT_SOURCE_DIR}/../shared/data/grid-s1")
target_link_libraries(speech_bench PRIVATE avatar_speech_sphinx avatar_audio benchmark::benchmark likeness_warnings)
set_target_properties(speech_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# likeness build's stages on a 1024 x 1024 photo (docs/performance.md).
add_executable(photo_bench photo_bench.cpp)
target_compile_definitions(photo_bench PRIVATE LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(photo_bench PRIVATE avatar_photo benchmark::benchmark likeness_warnings)
set_target_properties(photo_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# likeness say -o's export loop, render and encode timed apart (docs/performance.md).
add_executable(say_export_bench say_export_bench.cpp)
target_include_directories(say_export_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(say_export_bench PRIVATE LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(say_export_bench PRIVATE likeness_photo_app likeness_utterance avatar_train avatar_synth kiosk_media
                      likeness_warnings)
set_target_properties(say_export_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Decode + solve of a full automatic capture at 1280x800 / 1280x960 (docs/performance.md).
add_executable(calib_bench calib_bench.cpp)
target_link_libraries(calib_bench PRIVATE calib benchmark::benchmark likeness_warnings)
set_target_properties(calib_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
