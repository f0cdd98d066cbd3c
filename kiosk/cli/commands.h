#pragma once
// Each `likeness` subcommand registers itself on the app; the work is in its module, these
// files only parse options and report.
#include <CLI/CLI.hpp>

namespace likeness::cli {

void add_info_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_calib_command(CLI::App& app);
void add_build_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_say_command(CLI::App& app);
void add_points_command(CLI::App& app);

}  // namespace likeness::cli
