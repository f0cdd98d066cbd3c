# train: the stages of `likeness train` (track -> motion -> phones -> hmm -> rest -> report) over the modules.
add_library(avatar_train motion_stage.cpp rest_offset.cpp rest_stage.cpp model_files.cpp model_dir.cpp lip_aperture.cpp hmm_stage.cpp hmm_segments.cpp phone_stage.cpp boundary_stage.cpp pipeline.cpp
  report_logs.cpp report_figures.cpp report_modes_figure.cpp report_alignment.cpp report_markdown.cpp
  report_stage.cpp)
target_link_libraries(avatar_train PUBLIC avatar_capture avatar_motion avatar_mesh avatar_speech avatar_hmm avatar_synth
  PRIVATE avatar_speech_sphinx avatar_audio likeness_warnings)
target_compile_definitions(avatar_train PRIVATE LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
