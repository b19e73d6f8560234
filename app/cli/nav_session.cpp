#include "app/cli/nav_session.hpp"

#include <chrono>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/nav/control_adapter.hpp"
#include "app/backends/kinematic/kinematic_backend.hpp"
#include "app/nav/planner_adapter.hpp"
#include "app/nav/run_report.hpp"
#include "app/config/scenario_io.hpp"
// The parts land in main one by one; what has not landed yet is reported as unavailable.
#include "app/backends/sim/sim_backend.hpp"
#include "app/viz/rerun_nav_viewer.hpp"
#include "app/rerun/entities.hpp"

namespace ptnav::app {

namespace {

// The link poses of the simulated A1 for the viewer (empty source for other backends).
LinkPoseSource link_pose_source(RobotBackend* backend) {
  auto* sim = dynamic_cast<SimBackend*>(backend);
  if (!sim) return {};
  return [sim] { return link_poses(sim->simulation()); };
}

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
  if (req.map != "exact" && req.map != "sensed")
    throw std::invalid_argument(fmt::format("--map '{}': expected exact or sensed", req.map));
  if (req.controller != "ptc" && req.controller != "clf")
    throw std::invalid_argument(fmt::format("--controller '{}': expected ptc or clf", req.controller));
  if (req.backend != "sim" && req.backend != "kinematic")
    throw std::invalid_argument(fmt::format("--backend '{}': expected sim or kinematic", req.backend));
  if (!(req.timeout_s > 0)) throw std::invalid_argument(fmt::format("--timeout {}: must be positive", req.timeout_s));

  const std::string path = resolve_scenario_path(req.scenario);
  const Scenario scenario = load_scenario(path);
  const ClearanceModel truth = make_clearance_model(scenario, mesh_footprints(scenario, path));

  // backend
  std::unique_ptr<RobotBackend> backend;
  if (req.backend == "sim") {
    backend = make_sim_backend(scenario, path, config, req.seed);
  } else {
    backend = std::make_unique<KinematicBackend>(scenario, config.kinematic, truth);
  }
  const BackendCapabilities caps = backend->capabilities();
  if (req.map == "sensed" && !caps.has_lidar)
    throw std::invalid_argument(fmt::format("--map sensed needs a backend with a LiDAR; '{}' has none (use --map exact)",
                                            caps.name));

  // high level and controller
  PlannerSetup ps;
  ps.sensed = req.map == "sensed";
  ps.fault_after_s = req.planner_fault_after_s;
  ps.viewer = !req.headless || req.sinks.serve || !req.sinks.rrd_path.empty() || req.extra_sink;
  std::unique_ptr<HighLevelPlanner> planner = make_high_level_planner(scenario, path, config, truth, ps);
  std::unique_ptr<LocalController> controller = make_local_controller(req.controller, config.reactive);
  const std::string planner_name = planner->name();

  // viewer: the recording session (file / stdout / live page) and what the run shows in it
  RunOutput out;
  rerun::SinkOptions so = req.sinks;
  if (!req.headless && so.rrd_path.empty() && !req.extra_sink) so.serve = true;  // the default: watch it live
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
    viewer = std::make_unique<RerunNavViewer>(rec, link_pose_source(backend.get()));
    viewer->set_scenario_file(path);
    if (const auto* sim = dynamic_cast<const SimBackend*>(backend.get())) {
      log_robot_visuals(rec, sim->simulation().model());
      viewer->set_articulated(true);
    }
    if (!out.viewer_url.empty() && on_viewer_ready) on_viewer_ready(out.viewer_url);
  }
  NavViewer* viewer_ptr = viewer.get();

  // run
  NavigatorParams np = config.nav;
  np.control_rate_hz = config.reactive.control_rate_hz;  // one rate: the law is discretised at it
  Navigator nav(scenario, np, backend.get(), std::move(planner), std::move(controller), viewer_ptr);
  RunOptions ro;
  ro.fast = req.fast;
  ro.timeout_s = req.timeout_s;
  out.result = nav.run(ro, stop_flag);
  out.exit_code = exit_code_for(out.result);
  RunInfo info{scenario.name, caps.name, req.controller, req.map, planner_name, req.fast, req.seed};
  out.report = run_report_json(info, out.result, out.exit_code);
  if (!req.report.empty()) write_run_report(req.report, out.report);
  viewer.reset();
  if (session) session->finish();  // the file appears; a live page lingers
  if (extra_rec) extra_rec->close();
  return out;
}

}  // namespace ptnav::app
