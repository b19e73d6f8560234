// `ptnav fake-a1 [--port 8082] [SCENARIO]`: a protocol-faithful fake A1 (sport-mode high-level
// UDP server) on 127.0.0.1, backed by the Bullet simulation, with fault injection
// (app/backends/a1/fake_a1.hpp). The peer of the live-backend tests and of anyone trying
// `ptnav run --backend a1` without a robot.
#include <atomic>
#include <csignal>

#include <spdlog/spdlog.h>

#include "app/backends/a1/fake_a1.hpp"
#include "app/cli/cli.hpp"
#include "app/config/scenario_io.hpp"

namespace ptnav::app {

namespace {
std::atomic<bool> g_fake_stop{false};
extern "C" void on_fake_signal(int) { g_fake_stop = true; }
}  // namespace

void add_fake_a1_command(CLI::App* app, CliContext* ctx) {
  static a1::FakeA1Options o;
  static std::string scenario;
  CLI::App* cmd = app->add_subcommand("fake-a1", "a fake A1 robot on 127.0.0.1 speaking the high-level UDP protocol "
                                                 "(Bullet simulation behind it; fault injection for tests)");
  cmd->add_option("SCENARIO", scenario, "world and start pose (built-in name or file; default: flat empty ground)");
  cmd->add_option("--port", o.port, "UDP port to listen on")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd->add_option("--layout", o.layout_bytes, "HighState bytes: 265 (v3.3.1), 1025 (3.3.4) or 256 (v3.2: a version mismatch)")
      ->check(CLI::IsMember({265, 1025, 256}))
      ->capture_default_str();
  cmd->add_option("--rate", o.rate_hz, "HighState rate [Hz]")->capture_default_str();
  cmd->add_option("--drop", o.drop, "fraction of HighStates not sent");
  cmd->add_option("--corrupt-crc", o.corrupt_crc, "fraction of HighStates sent with a wrong checksum");
  cmd->add_option("--short", o.short_datagrams, "fraction of HighStates sent truncated");
  cmd->add_option("--reorder", o.reorder, "fraction of HighStates sent after the next one");
  cmd->add_option("--delay-ms", [](const std::vector<std::string>& v) {
    o.delay_s = std::stod(v.at(0)) / 1e3;
    return true;
  }, "every HighState leaves this many ms late");
  cmd->add_option("--silent-at", o.silent_at_s, "stop sending at this time after the first HighCmd [s]");
  cmd->add_option("--silent-for", o.silent_for_s, "... for this long (default: for good) [s]");
  cmd->add_option("--restart-at", o.restart_at_s, "reboot at this time: 0.5 s silent, odometry back to zero [s]");
  cmd->add_option("--duration", o.duration_s, "exit after this many seconds (default: until Ctrl-C)");
  cmd->add_option("--log", o.log_file, "write every received datagram as a JSON line to FILE, then a summary line");
  cmd->add_option("--seed", o.seed, "seed of the fault injection and the simulation");
  cmd->callback([ctx] {
    guarded(ctx, [&] {
      std::signal(SIGINT, on_fake_signal);
      std::signal(SIGTERM, on_fake_signal);
      Scenario world;
      std::string path;
      if (scenario.empty()) {
        world = a1::fake_a1_default_world();
      } else {
        path = resolve_scenario_path(scenario);
        world = load_scenario(path);
      }
      const a1::FakeA1Summary s = a1::run_fake_a1(world, path, ctx->config(), o, [] { return g_fake_stop.load(); });
      spdlog::info("fake-a1: {} datagrams received ({} valid HighCmds, {} walking), {} HighStates sent, "
                   "{:.1f} s simulated, {} collisions{}",
                   s.received, s.valid, s.walking, s.states_sent, s.sim_time, s.collisions, s.fallen ? ", FELL" : "");
      return kExitOk;
    });
  });
}

}  // namespace ptnav::app
