// likeness info: which Vulkan device and driver this machine would render with.
#include <cstdio>

#include "engine/context.h"
#include "kiosk/cli/commands.h"

namespace likeness::cli {

void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print the Vulkan device, driver, API version and build type");
  cmd->footer("Example: likeness info\nLIKENESS_DEVICE=<index or name part> picks a device.");
  cmd->callback([] {
    engine::ContextOptions options;
    options.validation = engine::Validation::Off;
    engine::Context context(options);
    const auto& info = context.info();
    std::printf("device:      %s (%s)\n", info.name.c_str(), info.type_name().c_str());
    std::printf("driver:      %s %s\n", info.driver_name.c_str(), info.driver_info.c_str());
    std::printf("vulkan api:  %s\n", info.api_version_string().c_str());
    std::printf("msaa:        up to %ux\n", [&] {
      uint32_t best = 1;
      for (uint32_t s = 1; s <= 64; s <<= 1)
        if (info.color_depth_sample_counts & s) best = s;
      return best;
    }());
#ifdef NDEBUG
    std::printf("build type:  release\n");
#else
    std::printf("build type:  debug\n");
#endif
    const auto names = engine::list_device_names();
    std::printf("devices:    ");
    for (size_t i = 0; i < names.size(); ++i) std::printf(" [%zu] %s", i, names[i].c_str());
    std::printf("\n");
  });
}

}  // namespace likeness::cli
