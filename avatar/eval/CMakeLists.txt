# eval: `likeness eval`, synthesized motion against the real video of the same sentence
# (tracking with a cache, the training's normalisation, the four methods, the measures, JSON).
find_package(nlohmann_json REQUIRED)
add_library(avatar_eval
  metrics.cpp
  viseme_baseline.cpp
  clip_score.cpp
  eval_data.cpp
  corpus_timing.cpp
  eval_run.cpp
  eval_json.cpp
  aligner_timing.cpp
  word_errors.cpp)
target_link_libraries(avatar_eval
  PUBLIC avatar_train avatar_synth avatar_capture avatar_speech nlohmann_json::nlohmann_json
  PRIVATE avatar_speech_espeak avatar_speech_sphinx avatar_audio likeness_warnings)
