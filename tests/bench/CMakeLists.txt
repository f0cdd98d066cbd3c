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
target_link_libraries(avatar_render_bench PRIVATE likeness_app benchmark::benchmark likeness_warnings)
set_target_properties(avatar_render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
