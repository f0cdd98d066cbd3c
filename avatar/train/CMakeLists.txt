# train: the stages of `likeness train` (track -> motion -> hmm -> report) over the modules.
add_library(avatar_train motion_stage.cpp model_files.cpp hmm_stage.cpp pipeline.cpp)
target_link_libraries(avatar_train PUBLIC avatar_capture avatar_motion avatar_mesh avatar_speech avatar_hmm PRIVATE likeness_warnings)
