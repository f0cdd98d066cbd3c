# HMM training, alignment, tree clustering and the model file (paper, section 3.2). Pure CPU
# library over Eigen: no video, landmark or speech code.
add_library(avatar_hmm
  model_set.cpp
  deltas.cpp
  flat_start.cpp
  uniform_alignment.cpp
  network.cpp
  gaussian.cpp
  forward_backward.cpp
  accumulators.cpp
  baum_welch.cpp
  viterbi.cpp
  phones.cpp
  questions.cpp
  triphones.cpp
  clustering.cpp
  tree_lookup.cpp
  durations.cpp
  topology.cpp
  model_file_write.cpp
  model_file_read.cpp)
target_link_libraries(avatar_hmm PUBLIC avatar_common Eigen3::Eigen Threads::Threads PRIVATE likeness_warnings)
