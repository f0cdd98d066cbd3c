# speech: phone set and pronunciation dictionary (text and audio front ends come with synthesis).
add_library(avatar_speech phone_set.cpp lexicon.cpp)
target_link_libraries(avatar_speech PUBLIC avatar_common PRIVATE avatar_hmm likeness_warnings)

# Phone timing as HTK .lab and Praat TextGrid files.
target_sources(avatar_speech PRIVATE phone_export.cpp)

# Text to speech through eSpeak NG's C library, each call in a forked child (espeak_synthesizer.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
add_library(avatar_speech_espeak
  espeak_phones.cpp espeak_text.cpp espeak_stress.cpp espeak_engine.cpp espeak_child_process.cpp
  espeak_timing.cpp espeak_synthesizer.cpp)
target_link_libraries(avatar_speech_espeak PUBLIC avatar_speech PRIVATE PkgConfig::ESPEAK_NG likeness_warnings)
