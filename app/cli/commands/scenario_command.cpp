// `ptnav scenario list|check|format`: lists the built-in scenarios, checks or normalises a file.
#include <filesystem>
#include <iostream>

#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/config/asset_paths.hpp"
#include "app/config/scenario_io.hpp"

namespace ptnav::app {

void add_scenario_command(CLI::App* app, CliContext* ctx) {
  CLI::App* cmd = app->add_subcommand("scenario", "list, check or normalise scenario files");
  cmd->require_subcommand(1);
  CLI::App* list = cmd->add_subcommand("list", "list the built-in scenarios");
  list->callback([ctx] {
    guarded(ctx, [] {
      const auto dir = std::filesystem::path(source_path("config/scenarios"));
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".yaml") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        const Scenario s = load_scenario(f.string());
        std::cout << f.stem().string() << "\t" << s.goals.size() << " goals, " << s.obstacles.size()
                  << " obstacles\t" << s.description << "\n";
      }
      return kExitOk;
    });
  });
  static std::string file;
  CLI::App* check = cmd->add_subcommand("check", "load and validate a scenario (file or built-in name)");
  check->add_option("SCENARIO", file)->required();
  check->callback([ctx] {
    guarded(ctx, [] {
      const Scenario s = load_scenario(resolve_scenario_path(file));
      spdlog::info("{}: ok ('{}', {} goals, {} obstacles, {} terrain features, {} disturbances)", file, s.name,
                   s.goals.size(), s.obstacles.size(), s.terrain.size(), s.disturbances.size());
      return kExitOk;
    });
  });
  static std::string in_file, out_file;
  CLI::App* format = cmd->add_subcommand("format", "rewrite a scenario in the canonical layout");
  format->add_option("SCENARIO", in_file)->required();
  format->add_option("-o,--out", out_file, "output file (default: stdout)");
  format->callback([ctx] {
    guarded(ctx, [] {
      const Scenario s = load_scenario(resolve_scenario_path(in_file));
      if (out_file.empty()) std::cout << scenario_to_yaml(s);
      else save_scenario(s, out_file);
      return kExitOk;
    });
  });
}

}  // namespace ptnav::app
