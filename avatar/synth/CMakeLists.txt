# synth: facial motion synthesis from a phone timing (paper, sections 4 and 5.2): tied triphone
# states with durations, MLPG trajectories at any frame rate, seeded blinks and Eyes Alive gaze,
# and the motion-track file. Pure CPU library over Eigen.
add_library(avatar_synth
  random.cpp
  state_sequence.cpp
  band_cholesky.cpp
  mlpg.cpp
  trajectory.cpp
  blink.cpp
  gaze.cpp
  motion_file.cpp
  synthesize.cpp
  track_figure.cpp)
target_link_libraries(avatar_synth PUBLIC avatar_hmm avatar_speech avatar_common Eigen3::Eigen PRIVATE likeness_warnings)
