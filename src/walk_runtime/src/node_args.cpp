#include "walk_runtime/node_args.hpp"

#include <cstdlib>
#include <filesystem>

#include "walk_runtime/command_line.hpp"

namespace walk::runtime {

NodeOptions parse_node_args(int argc, const char* const* argv, const std::string& default_name) {
  NodeOptions options;
  options.name = default_name;
  CLI::App app("A process of the walking stack ('" + default_name +
                   "' by default). Its parameters: `walkctl get NAME` while it runs, and the comments of its "
                   "--config file (config/).",
               argc > 0 ? std::filesystem::path(argv[0]).filename().string() : default_name);
  set_up_command_line(app);
  app.add_option("--name", options.name, "node name on the DDS graph (walkctl NAME), 1 to 31 characters")
      ->check(CLI::Validator(
          [](const std::string& name) {
            return name.empty() || name.size() > 31 ? std::string("expected 1 to 31 characters") : std::string();
          },
          ""))
      ->type_name("NAME");
  app.add_option("--config", options.config_path, "YAML configuration (empty: the defaults)");
  add_overrides_option(app, options.overrides,
                       "override one configuration key, key.path=value (YAML value); repeatable");
  app.add_flag("--inactive", "configure, then wait for `walkctl enable` instead of starting active");
  app.add_flag("--check-config", options.check_config,
               "read and check the configuration and --set overrides, then exit: 0 valid, 2 refused (no DDS)");
  // Nothing has started yet, so --help, --version and a usage error end the process here.
  if (const auto exit_code = parse_command_line(app, argc, argv)) std::exit(*exit_code);
  options.start_active = app.count("--inactive") == 0;
  return options;
}

}  // namespace walk::runtime
