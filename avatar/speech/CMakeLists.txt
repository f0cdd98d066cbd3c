# speech: phone set and pronunciation dictionary (text and audio front ends come with synthesis).
add_library(avatar_speech phone_set.cpp lexicon.cpp)
target_link_libraries(avatar_speech PUBLIC avatar_common PRIVATE avatar_hmm likeness_warnings)
