#pragma once
// The options that say what is to be spoken (--text, --text-file, --audio, --transcript,
// --voice, --rate), shared by `likeness synth` and `likeness say` so both read the same way.
#include <CLI/CLI.hpp>

#include "kiosk/app/utterance.h"

namespace likeness::cli {

// `request` must outlive the command (it is filled when the command line is parsed).
void add_utterance_options(CLI::App& cmd, app::UtteranceRequest& request);

}  // namespace likeness::cli
