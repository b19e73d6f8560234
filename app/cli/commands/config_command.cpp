// `ptnav config show|check FILE`: prints the effective parameters or checks a parameter file.
#include <iostream>

#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"

namespace ptnav::app {

void add_config_command(CLI::App* app, CliContext* ctx) {
  CLI::App* cmd = app->add_subcommand("config", "show or check parameters");
  cmd->require_subcommand(1);
  CLI::App* show = cmd->add_subcommand("show", "print the effective parameters (defaults, file, --set) as YAML");
  show->callback([ctx] {
    guarded(ctx, [ctx] {
      std::cout << app_config_to_yaml(ctx->config());
      return kExitOk;
    });
  });
  static std::string file;
  CLI::App* check = cmd->add_subcommand("check", "check a parameter file; errors name file, line and key");
  check->add_option("FILE", file, "parameter YAML file")->required();
  check->callback([ctx] {
    guarded(ctx, [] {
      (void)load_app_config(file);
      spdlog::info("{}: ok", file);
      return kExitOk;
    });
  });
}

}  // namespace ptnav::app
