# speech: phone set and pronunciation dictionary (text and audio front ends come with synthesis).
add_library(avatar_speech phone_set.cpp lexicon.cpp boundary_corrections.cpp)
target_link_libraries(avatar_speech PUBLIC avatar_common PRIVATE avatar_hmm likeness_warnings)

# Phone timing as HTK .lab and Praat TextGrid files.
target_sources(avatar_speech PRIVATE phone_export.cpp)

# Text to speech through eSpeak NG's C library, in worker processes (espeak_synthesizer.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)
add_library(avatar_speech_espeak
  espeak_phones.cpp espeak_text.cpp espeak_stress.cpp espeak_engine.cpp espeak_child_process.cpp
  espeak_timing.cpp espeak_synthesizer.cpp)
target_link_libraries(avatar_speech_espeak PUBLIC avatar_speech PRIVATE PkgConfig::ESPEAK_NG likeness_warnings)

# Recorded speech to phone timing through PocketSphinx 5prealpha forced alignment (speech_aligner.h).
# Debian's .pc files name /usr/include/sphinxbase, which the package does not ship (its headers
# are under the multiarch folder): an imported target would refuse the missing path, so only
# the existing include folders are used.
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx sphinxbase)
set(_sphinx_includes "")
foreach(dir IN LISTS POCKETSPHINX_INCLUDE_DIRS)
  if(EXISTS "${dir}")
    list(APPEND _sphinx_includes "${dir}")
  endif()
endforeach()
add_library(avatar_speech_sphinx
  sphinx_decoder.cpp sphinx_transcript.cpp sphinx_stress.cpp sphinx_timing.cpp speech_edges.cpp speech_aligner.cpp)
target_include_directories(avatar_speech_sphinx SYSTEM PRIVATE ${_sphinx_includes})
target_link_libraries(avatar_speech_sphinx
  PUBLIC avatar_speech avatar_audio avatar_common
  PRIVATE avatar_speech_espeak ${POCKETSPHINX_LIBRARIES} likeness_warnings)
