// `ptnav edit [SCENARIO] [--port P]`: the scenario editor page on 127.0.0.1, the scenario live in
// the viewer, edits over the control channel (app/net/PROTOCOL.md). A new empty scenario when
// none is given (saved into the current folder).
#include <atomic>
#include <filesystem>
#include <iostream>
#include <thread>

#include <spdlog/spdlog.h>

#include "app/cli/commands/edit_command.hpp"
#include "app/config/scenario_io.hpp"
#include "app/editor/edit_session.hpp"
#include "app/editor/scenario_viewer.hpp"
#include "app/cli/nav_session.hpp"
#include "app/net/control_channel.hpp"
#include "app/rerun/live_server.hpp"
#include "app/rerun/sink_options.hpp"

namespace ptnav::app {
namespace {

// A file to edit; a shipped scenario becomes an unsaved copy saved into the current folder.
editor::ScenarioDocument open_for_editing(const std::string& path) {
  if (!is_builtin_scenario(path)) return editor::ScenarioDocument::open(path);
  spdlog::info("{} is a built-in scenario: editing a copy (Save asks for a file name, written to {})", path,
               std::filesystem::current_path().string());
  return editor::ScenarioDocument::open_copy(path, std::filesystem::current_path().string());
}

// The page's stream shared by several recordings: a run ending must not end the stream.
class SharedSink final : public rerun::RrdSink {
 public:
  explicit SharedSink(std::unique_ptr<rerun::RrdSink> inner) : inner_(std::move(inner)) {}
  void write(const rerun::EncodedMessage& m) override { inner_->write(m); }
  void flush() override { inner_->flush(); }
  void close() override { inner_->flush(); }
 private:
  std::unique_ptr<rerun::RrdSink> inner_;
};

// The page's Run button: a simulated run (Bullet A1, LiDAR into the maps, A* + MINCO, PT law) of
// the scenario as edited, on a thread, drawn as its own recording in the same page.
class EditRun final {
 public:
  EditRun(CliContext* ctx, rerun::LiveServer* server, net::ControlChannel* channel)
      : ctx_(ctx), server_(server), channel_(channel) {}
  ~EditRun() { stop(); }

  net::ControlReply control(const net::EditMessage& m, const Scenario& scenario, const std::string& folder) {
    net::ControlReply reply;
    if (m.op == net::Op::kRun) {
      if (running_.load()) return refuse("op: a run is going; stop or reset it first");
      if (scenario.goals.empty()) return refuse("op: the scenario has no goals to run to");
      stop();
      const std::string file = (std::filesystem::path(folder) / ".ptnav-edit-run.yaml").string();
      save_scenario(scenario, file);
      stop_flag_ = false;
      running_ = true;
      ++runs_;
      channel_->broadcast({{"type", "run"}, {"state", "running"}, {"run", runs_}});
      thread_ = std::thread([this, file] { body(file); });
    } else {
      stop();
      channel_->broadcast({{"type", "run"}, {"state", m.op == net::Op::kReset ? "idle" : "stopped"}, {"run", runs_}});
    }
    reply.answer = {{"ok", true}, {"run", runs_}};
    return reply;
  }

  void stop() {
    stop_flag_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  static net::ControlReply refuse(const std::string& error) {
    net::ControlReply r;
    r.http_status = 409;
    r.answer = {{"ok", false}, {"error", error}};
    return r;
  }

  void body(const std::string& file) {
    nlohmann::json event{{"type", "run"}, {"run", runs_}};
    try {
      RunRequest req;
      req.scenario = file;
      req.headless = true;
      req.timeout_s = 180.0;
      req.extra_sink = [this] { return std::make_unique<SharedSink>(server_->make_sink()); };
      const RunOutput out = run_navigation(req, ctx_->config(), {}, [this] { return stop_flag_.load(); });
      const RunResult& r = out.result;
      event["state"] = r.outcome == RunOutcome::kAllGoalsReached && r.collisions == 0 ? "reached"
                       : r.outcome == RunOutcome::kStopped ? "stopped" : "failed";
      event["t"] = r.sim_time;
      event["replans"] = r.replans;
      event["collisions"] = r.collisions;
      event["reason"] = r.reason;
    } catch (const std::exception& e) {
      event["state"] = "failed";
      event["reason"] = e.what();
    }
    std::error_code ec;
    std::filesystem::remove(file, ec);
    running_ = false;
    spdlog::info("editor run {}: {}", runs_, event.dump());
    channel_->broadcast(event);
  }

  CliContext* ctx_;
  rerun::LiveServer* server_;
  net::ControlChannel* channel_;
  std::thread thread_;
  std::atomic<bool> stop_flag_{false};
  std::atomic<bool> running_{false};
  int runs_{0};
};

}  // namespace

void add_edit_command(CLI::App* app, CliContext* ctx) {
  struct Args {
    std::string scenario;
    int port{9090};
    double seconds{-1.0};
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app->add_subcommand("edit", "edit a scenario in the viewer page (new empty scenario if none given)");
  cmd->add_option("SCENARIO", args->scenario, "scenario file or built-in name (saving goes to its folder)");
  cmd->add_option("--port", args->port, "port of the page on 127.0.0.1 (default 9090; 0 = any free port)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--seconds", args->seconds, "stop serving after S seconds (default: until Ctrl-C)");
  cmd->callback([ctx, args] {
    guarded(ctx, [&] {
      editor::ScenarioDocument doc = args->scenario.empty()
                                         ? editor::ScenarioDocument::empty(std::filesystem::current_path().string())
                                         : open_for_editing(resolve_scenario_path(args->scenario));
      rerun::LiveServerOptions o;
      o.port = args->port;
      rerun::LiveServer server(o);
      editor::EditSession session(std::move(doc));
      editor::ScenarioViewer viewer(std::make_unique<SharedSink>(server.make_sink()));
      session.with_document([&](editor::ScenarioDocument* d) { viewer.show(*d); });
      std::string selected;
      session.add_listener([&](const editor::ScenarioDocument& d, const net::EditMessage&) {
        viewer.show(d);
        viewer.select(d, selected);  // the overlay follows the item (or goes when it does)
      });
      session.set_view_control([&](const editor::ScenarioDocument& d, const net::EditMessage& m) {
        if (m.op == net::Op::kSelect) {
          selected = m.id;
          viewer.select(d, selected);
        } else if (m.from && m.to) {
          viewer.measure(std::pair{Eigen::Vector3d((*m.from)[0], (*m.from)[1], (*m.from)[2]),
                                   Eigen::Vector3d((*m.to)[0], (*m.to)[1], (*m.to)[2])});
        } else {
          viewer.measure(std::nullopt);
        }
      });
      net::ControlChannel channel(&server, session.handlers());
      EditRun run(ctx, &server, &channel);
      session.set_run_control([&](const net::EditMessage& m) {
        Scenario scenario;
        std::string folder;
        session.with_document([&](editor::ScenarioDocument* d) {
          scenario = d->scenario();
          folder = d->folder();
        });
        return run.control(m, scenario, folder);
      });
      const std::string url = server.url() + "editor.html";
      // "viewer page: URL" is the line scripts wait for (tests/web/browser_support.cjs).
      spdlog::info("viewer page: {}  (the scenario editor; Ctrl-C to stop)", url);
      std::cout << "ptnav edit: open " << url << " in a browser" << std::endl;
      rerun::wait_for_interrupt(args->seconds);
      return kExitOk;
    });
  });
}

}  // namespace ptnav::app
