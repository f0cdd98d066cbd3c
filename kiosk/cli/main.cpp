// likeness: one program, one subcommand per job. Expected failures (bad files, no device) end
// with a message naming the cause and exit status 1; usage errors with status 2 (CLI11's).
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "kiosk/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"likeness: a speaking face from a single photograph (Vulkan)"};
  app.require_subcommand(1);
  likeness::cli::add_info_command(app);
  likeness::cli::add_render_command(app);
  likeness::cli::add_train_command(app);
  likeness::cli::add_calib_command(app);
  likeness::cli::add_build_command(app);
  likeness::cli::add_plot_command(app);
  likeness::cli::add_eval_command(app);
  likeness::cli::add_synth_command(app);
  likeness::cli::add_say_command(app);
  likeness::cli::add_project_command(app);
  likeness::cli::add_points_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "likeness: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
