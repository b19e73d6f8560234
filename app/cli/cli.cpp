#include "app/cli/cli.hpp"

#include <filesystem>
#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/backends/a1/udp_socket.hpp"
#include "app/rerun/live_server.hpp"
#include "app/cli/version.hpp"
#include "app/cli/commands/edit_command.hpp"

namespace ptnav::app {

const AppConfig& CliContext::config() {
  if (!loaded_) {
    const std::string path = config_path.empty() ? default_config_path() : config_path;
    if (!config_path.empty() || std::filesystem::exists(path)) {
      config_ = load_app_config(path);
    }
    for (const std::string& o : overrides) apply_override(&config_, o);
    apply_paper_literal(&config_);
    loaded_ = true;
  }
  return config_;
}

void guarded(CliContext* ctx, const std::function<int()>& body) {
  try {
    ctx->exit_code = body();
  } catch (const LoadError& e) {
    spdlog::error("{}", e.what());
    ctx->exit_code = kExitBadInput;
  } catch (const rerun::ListenError& e) {
    spdlog::error("{}", e.what());
    ctx->exit_code = kExitPortInUse;
  } catch (const a1::UdpError& e) {
    spdlog::error("{}", e.what());
    ctx->exit_code = kExitPortInUse;
  } catch (const rerun::SinkError& e) {
    spdlog::error("{}", e.what());
    ctx->exit_code = kExitIoError;
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    ctx->exit_code = kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    ctx->exit_code = kExitFailure;
  }
}

std::string plural(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

int run_cli(int argc, char** argv) {
  // Logs go to stderr so that stdout stays free for data (e.g. `--rrd -`).
  auto logger = spdlog::stderr_color_mt("ptnav");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");

  CLI::App app{"ptnav: prescribed-time reactive planning for a quadruped (Unitree A1)", "ptnav"};
  app.set_version_flag("--version", version_string());
  app.require_subcommand(1);
  app.fallthrough();
  // Every option's help shows its default (subcommands inherit this).
  app.option_defaults()->always_capture_default();
  CliContext ctx;
  app.add_option("--config", ctx.config_path, "parameter file (default: config/ptnav.yaml)");
  app.add_option("--set", ctx.overrides, "override one parameter, KEY=VALUE (e.g. reactive.pt.k_r=0.05; planner.literal=true: the paper-literal mode, eqs. (6), (7), (12), (13) as printed)");
  app.add_option("--log-level", ctx.log_level, "trace|debug|info|warn|error|off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.parse_complete_callback([&] { spdlog::set_level(spdlog::level::from_str(ctx.log_level)); });

  add_config_command(&app, &ctx);
  add_scenario_command(&app, &ctx);
  add_walk_command(&app, &ctx);
  add_study_command(&app, &ctx);
  add_plan_command(&app, &ctx);
  add_view_command(&app, &ctx);
  add_rrd_demo_command(&app, &ctx);
  add_run_command(&app, &ctx);
  add_render_command(&app, &ctx);
  add_experiments_command(&app, &ctx);
  add_fake_a1_command(&app, &ctx);
  add_edit_command(&app, &ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return ctx.exit_code;
}

}  // namespace ptnav::app
