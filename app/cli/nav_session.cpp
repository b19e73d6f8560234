#include "app/cli/nav_session.hpp"

#include <chrono>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/cli/run_channel.hpp"
#include "app/nav/control_adapter.hpp"
#include "app/backends/a1/a1_backend.hpp"
#include "app/backends/kinematic/kinematic_backend.hpp"
#include "app/nav/planner_adapter.hpp"
#include "app/nav/run_report.hpp"
#include "app/config/enum_names.hpp"
#include "app/config/scenario_io.hpp"
#include "app/backends/sim/sim_backend.hpp"
#include "app/supervision/supervision_session.hpp"
#include "app/viz/rerun_nav_viewer.hpp"
#include "app/rerun/entities.hpp"

namespace ptnav::app {

namespace {

// Feeds every call to two viewers (the recording's, then the observer), either may be null.
class TeeViewer final : public NavViewer {
 public:
  TeeViewer(NavViewer* a, NavViewer* b) : a_(a), b_(b) {}
  void begin(const Scenario& s) override { each([&](NavViewer* v) { v->begin(s); }); }
  void frame(const NavFrame& f) override { each([&](NavViewer* v) { v->frame(f); }); }
  void plan(double t, const HighLevelResult& r) override { each([&](NavViewer* v) { v->plan(t, r); }); }
  void map(double t, const HighLevelResult& r) override { each([&](NavViewer* v) { v->map(t, r); }); }
  void event(double t, const std::string& l, const std::string& x) override { each([&](NavViewer* v) { v->event(t, l, x); }); }
  void finish() override { each([&](NavViewer* v) { v->finish(); }); }

 private:
  template <class F>
  void each(F&& f) {
    if (a_) f(a_);
    if (b_) f(b_);
  }
  NavViewer* a_;
  NavViewer* b_;
};

}  // namespace

int exit_code_for(const RunResult& r) {
  switch (r.outcome) {
    case RunOutcome::kAllGoalsReached: return r.collisions > 0 ? kExitRobotFault : kExitOk;
    case RunOutcome::kRobotFault: return kExitRobotFault;
    case RunOutcome::kPlannerFault: return kExitPlannerFault;
    case RunOutcome::kControllerFault: return kExitControllerFault;
    case RunOutcome::kTimeout: return kExitTimeout;
    case RunOutcome::kStopped: return kExitFailure;
  }
  return kExitFailure;
}

RunOutput run_navigation(const RunRequest& req, const AppConfig& config,
                         const std::function<void(const std::string&)>& on_viewer_ready,
                         const std::function<bool()>& stop_flag) {
  // options
  const MapSource map_source = parse_enum_option<MapSource>(req.map, "--map");
  const ReactiveController controller_kind = parse_enum_option<ReactiveController>(req.controller, "--controller");
  const BackendKind backend_kind = parse_enum_option<BackendKind>(req.backend, "--backend");
  if (backend_kind == BackendKind::kA1 && map_source != MapSource::kExact)
    throw std::invalid_argument(fmt::format("--backend a1 needs --map exact: the A1's high-level state has no LiDAR "
                                            "(got --map {})", req.map));
  if (req.edit && backend_kind == BackendKind::kA1)
    throw std::invalid_argument("--edit: only a simulated run can be edited (got --backend a1)");
  if (req.edit && req.headless) throw std::invalid_argument("--edit needs the live page (drop --headless)");
  if (!(req.timeout_s > 0)) throw std::invalid_argument(fmt::format("--timeout {}: must be positive", req.timeout_s));

  const std::string path = resolve_scenario_path(req.scenario);
  const Scenario scenario = load_scenario(path);
  const ClearanceModel truth = make_clearance_model(scenario, mesh_footprints(scenario, path));

  // Is the live page served? Then it carries the supervision (sim and a1).
  const bool page_served = req.sinks.serve || req.edit || static_cast<bool>(req.on_channel) ||
                           (!req.headless && req.sinks.rrd_path.empty() && !req.extra_sink);
  const bool supervised = page_served && (backend_kind == BackendKind::kSim || backend_kind == BackendKind::kA1);

  // backend
  std::unique_ptr<RobotBackend> backend;
  a1::A1Backend* live_a1 = nullptr;  // the live robot's link statistics go into the report
  if (backend_kind == BackendKind::kSim) {
    backend = make_sim_backend(scenario, path, config, req.seed);
  } else if (backend_kind == BackendKind::kA1) {
    a1::A1BackendOptions ao;
    ao.address = req.a1_address;
    ao.local_port = req.a1_local_port;
    ao.auto_arm = !supervised;  // with a page, only the page arms the robot
    auto b = std::make_unique<a1::A1Backend>(scenario, config.a1, ao);
    live_a1 = b.get();
    backend = std::move(b);
  } else {
    backend = std::make_unique<KinematicBackend>(scenario, config.kinematic, truth);
  }
  const BackendCapabilities caps = backend->capabilities();
  if (map_source == MapSource::kSensed && !caps.has_lidar)
    throw std::invalid_argument(fmt::format("--map sensed needs a backend with a LiDAR; '{}' has none (use --map exact)",
                                            caps.name));

  // high level and controller
  PlannerSetup ps;
  ps.sensed = map_source == MapSource::kSensed;
  ps.fault_after_s = req.planner_fault_after_s;
  ps.time_budget = !req.fast;  // --fast: deterministic (the work budgets only)
  ps.viewer = !req.headless || req.sinks.serve || !req.sinks.rrd_path.empty() || static_cast<bool>(req.observer) ||
              req.extra_sink;
  std::unique_ptr<HighLevelPlanner> planner = make_high_level_planner(scenario, path, config, truth, ps);
  HighLevelPlanner* planner_ptr = planner.get();  // edits reach its maps (the navigator owns it)
  // The lead for the body's lag: the kinematic backend's own (its lag is a known first-order one),
  // reactive.lag_compensation_s for the A1 (sim and live).
  ReactiveParams law = config.reactive;
  if (backend_kind == BackendKind::kKinematic) law.lag_compensation_s = config.kinematic.lag_compensation_s;
  std::unique_ptr<LocalController> controller = make_local_controller(controller_kind, law);
  const std::string planner_name = planner->name();

  // viewer: the recording session (file / stdout / live page) and what the run shows in it
  RunOutput out;
  rerun::SinkOptions so = req.sinks;
  if (!req.headless && so.rrd_path.empty() && !req.extra_sink) so.serve = true;  // the default: watch it live
  if (req.edit || req.on_channel) so.serve = true;  // the control channel lives on the page's server
  const std::string rec_name = fmt::format("run {} (seed {})", scenario.name, req.seed);
  std::unique_ptr<rerun::RecordingSession> session = rerun::RecordingSession::open(so, rec_name);
  // The editor's page: the run as its own recording on the page's stream.
  std::unique_ptr<rerun::RecordingStream> extra_rec;
  if (!session && req.extra_sink) {
    extra_rec = std::make_unique<rerun::RecordingStream>(std::string(rerun::kApplicationId),
                                                         fmt::format("{}-{:x}", rec_name, std::chrono::system_clock::now().time_since_epoch().count()));
    extra_rec->add_sink(req.extra_sink());
    extra_rec->send_default_blueprint();
    rerun::RecordingInfo info;
    info.name = "ptnav " + rec_name;
    extra_rec->log_static(rerun::entities::kProperties, info);
    extra_rec->log_static(rerun::entities::kWorld, rerun::ViewCoordinates::right_hand_z_up());
  }
  rerun::RecordingStream* rec = session ? &session->rec() : extra_rec.get();
  std::unique_ptr<RerunNavViewer> viewer;
  if (rec != nullptr) {
    if (session && session->server()) out.viewer_url = session->server()->url();
    // The legs are drawn when the backend offers them (ArticulatedRobot), else the trunk box.
    const ArticulatedRobot* articulated = backend->articulated();
    viewer = std::make_unique<RerunNavViewer>(rec, link_pose_source(backend.get()));
    viewer->set_scenario_file(path);
    if (articulated) {
      log_robot_visuals(rec, articulated->robot_model());
      viewer->set_articulated(true);
    }
  }
  // the control channel on the page's server (editing, other pages' operations: the supervision)
  std::unique_ptr<RunChannel> channel;
  if (session && session->server() && (req.edit || req.on_channel || supervised)) {
    RunChannelOptions co;
    // a supervised run without --edit (always on a real robot): the page's goal tool sets goals
    co.edit = req.edit || supervised;
    co.goals_only = !req.edit;
    co.goals_only_reason = backend_kind == BackendKind::kA1
        ? "on a real robot only goals may be edited during a run (the obstacles and the terrain are the real world's)"
        : "only goals may be edited during a supervised run (use `ptnav run SCENARIO --edit` to edit the world)";
    co.scenario_file = path;
    channel = std::make_unique<RunChannel>(session->server(), &session->rec(), co);
    if (co.edit && viewer) viewer->set_items_drawn(false);  // the editor draws them, by id, as they change
    if (req.edit) out.viewer_url += "editor.html";
  }
  if (rec != nullptr && !out.viewer_url.empty() && on_viewer_ready) on_viewer_ready(out.viewer_url);
  // supervision (sim, a1): the operator's rules over the backend, their ops on the channel
  std::unique_ptr<supervision::SupervisionSession> supervise;
  std::unique_ptr<NavViewer> supervise_observer;
  if (channel && supervised) {
    supervision::OperatorParams op;
    op.arm_from_page = req.arm_from_page || backend_kind == BackendKind::kA1;
    net::ControlChannel* ch = &channel->channel();
    supervise = std::make_unique<supervision::SupervisionSession>(op, backend.get(),
                                                                  [ch](nlohmann::json e) { ch->broadcast(std::move(e)); });
    supervise->add_ops_to(*ch);  // beside the editor's ops, never waiting for them
    supervise_observer = supervise->make_observer();
    spdlog::info("supervision: {}editor.html (e-stop, arm{}, lease, link health)", session->server()->url(),
                 op.arm_from_page ? "; the robot stands until armed there" : "");
  }

  NavViewer* viewer_ptr = viewer.get();
  std::unique_ptr<NavViewer> observer = req.observer ? req.observer(backend.get()) : nullptr;
  TeeViewer tee(viewer.get(), observer.get());
  if (observer) viewer_ptr = &tee;
  TeeViewer tee2(viewer_ptr, supervise_observer.get());
  if (supervise_observer) viewer_ptr = &tee2;

  // run
  NavigatorParams np = config.nav;
  np.control_rate_hz = config.reactive.control_rate_hz;  // one rate: the law is discretised at it
  Navigator nav(scenario, np, backend.get(), std::move(planner), std::move(controller), viewer_ptr);
  if (channel) {
    channel->attach(scenario, backend.get(), planner_ptr, [path](const Scenario& s) {
      return make_clearance_model(s, mesh_footprints(s, path));
    });
    if (req.on_channel) req.on_channel(*channel);
    nav.set_tick_hook(channel->tick_hook());
  }
  RunOptions ro;
  ro.fast = req.fast;
  ro.timeout_s = req.timeout_s;
  out.result = nav.run(ro, stop_flag);
  out.exit_code = exit_code_for(out.result);
  RunInfo info{scenario.name,
               caps.name,
               req.controller,
               req.map,
               planner_name,
               req.fast,
               req.seed,
               describe_law(req.controller, config.narrow_terrain, law.lag_compensation_s),
               describe_narrow_rule(config.narrow_terrain),
               config.planner.literal};
  out.report = run_report_json(info, out.result, out.exit_code);
  if (live_a1) out.report["a1_link"] = live_a1->link_stats_json();
  if (!req.report.empty()) write_run_report(req.report, out.report);
  viewer.reset();
  if (session) session->finish();  // the file appears; a live page lingers
  if (supervise) supervise->shutdown();  // no more pushes: the channel goes next
  channel.reset();                        // stops the page's server: no op reaches the supervision after this
  supervise.reset();
  if (extra_rec) extra_rec->close();
  return out;
}

}  // namespace ptnav::app
