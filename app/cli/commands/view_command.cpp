// `ptnav view FILE.rrd [--port P]`: opens a recording in the viewer page served on 127.0.0.1.
#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/rerun/live_server.hpp"
#include "app/rerun/sink_options.hpp"

namespace ptnav::app {

void add_view_command(CLI::App* app, CliContext* ctx) {
  struct Args {
    std::string file;
    int port{9090};
    std::string bind{"127.0.0.1"};
    double seconds{-1.0};
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app->add_subcommand("view", "open a recorded .rrd file in the Rerun web viewer page");
  cmd->add_option("file", args->file, "the .rrd recording")->required();
  cmd->add_option("--port", args->port, "port of the page on 127.0.0.1 (default 9090; 0 = any free port)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--bind", args->bind, "address to listen on (default 127.0.0.1)");
  cmd->add_option("--seconds", args->seconds, "stop serving after S seconds (default: until Ctrl-C)");
  cmd->callback([ctx, args] {
    guarded(ctx, [&] {
      rerun::check_rrd_file(args->file);  // not an .rrd -> invalid_argument -> kExitBadInput
      rerun::LiveServerOptions o;
      o.port = args->port;
      o.bind_address = args->bind;
      rerun::LiveServer server(o);
      server.serve_file(args->file);
      spdlog::info("viewer page: {}  (showing {}; Ctrl-C to stop)", server.url(), args->file);
      rerun::wait_for_interrupt(args->seconds);
      return kExitOk;
    });
  });
}

}  // namespace ptnav::app
