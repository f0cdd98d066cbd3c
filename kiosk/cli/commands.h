#pragma once
// Each `likeness` subcommand registers itself on the app; the work is in its module, these
// files only parse options and report.
#include <CLI/CLI.hpp>

namespace likeness::cli {

void add_info_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_calib_command(CLI::App& app);
void add_calib_intrinsics_command(CLI::App& calib_cmd);  // `calib intrinsics`, registered by add_calib_command
void add_build_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_say_command(CLI::App& app);
void add_project_command(CLI::App& app);
void add_points_command(CLI::App& app);
// `calib manual-window` and `calib capture` (cmd_calib_window.cpp), registered by add_calib_command.
void add_calib_manual_window(CLI::App& calib_cmd);
void add_calib_capture(CLI::App& calib_cmd);
// `calib verify` (cmd_calib_window.cpp): offscreen, on the projector's monitor, measured with a camera.
void add_calib_verify(CLI::App& calib_cmd);
// `calib camera-pose` (cmd_calib_camera_pose.cpp): the camera's model for --camera-model, from clicks.
void add_calib_camera_pose(CLI::App& calib_cmd);

}  // namespace likeness::cli
