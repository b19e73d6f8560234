#include "app/cli/run_channel.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include <spdlog/spdlog.h>

#include "app/config/scenario_io.hpp"

#include "app/editor/edit_session.hpp"
#include "app/editor/scenario_viewer.hpp"
#include "app/nav/nav_step.hpp"
#include "app/rerun/live_server.hpp"

namespace ptnav::app {

namespace {

// The item an accepted message acted on: its id, or for `add` the newest item of its list.
std::string cause_id(const editor::ScenarioDocument& doc, const net::EditMessage& m) {
  if (!m.id.empty() || m.op != net::Op::kAdd || !m.kind) return m.id;
  const editor::ItemIds& ids = doc.ids();
  const std::vector<std::string>* list = &ids.obstacles;
  switch (*m.kind) {
    case net::ItemKind::kGoal: list = &ids.goals; break;
    case net::ItemKind::kBox: case net::ItemKind::kCylinder: case net::ItemKind::kMesh: list = &ids.obstacles; break;
    case net::ItemKind::kRamp: case net::ItemKind::kPlank: case net::ItemKind::kRough: list = &ids.terrain; break;
    case net::ItemKind::kKick: case net::ItemKind::kDrag: list = &ids.disturbances; break;
  }
  return list->empty() ? std::string() : list->back();
}

// Why `m` is refused in a goals-only session (goal ids: `goals`), or "" when it is allowed.
std::string refuse_unless_goal(const net::EditMessage& m, const std::vector<std::string>& goals) {
  using net::Op;
  const auto is_goal = [&](const std::string& id) { return std::find(goals.begin(), goals.end(), id) != goals.end(); };
  switch (m.op) {
    case Op::kGet: case Op::kSelect: case Op::kMeasure: case Op::kUndo: case Op::kRedo: case Op::kSave:
    case Op::kReorderGoal:
      return "";
    case Op::kAdd:
      if (!m.kind) return "add";
      return *m.kind == net::ItemKind::kGoal ? "" : fmt::format("add {}", net::kind_name(*m.kind));
    case Op::kUpdate: case Op::kMove: case Op::kRotate: case Op::kRemove:
      return is_goal(m.id) ? "" : fmt::format("{} '{}' (not a goal)", net::op_name(m.op), m.id);
    default:
      return std::string(net::op_name(m.op));
  }
}

}  // namespace

RunChannel::RunChannel(rerun::LiveServer* server, rerun::RecordingStream* rec, const RunChannelOptions& options)
    : options_(options) {
  net::ControlHandlers handlers;
  if (options.edit) {
    session_ = std::make_unique<editor::EditSession>(
        is_builtin_scenario(options.scenario_file)
            ? editor::ScenarioDocument::open_copy(options.scenario_file, std::filesystem::current_path().string())
            : editor::ScenarioDocument::open(options.scenario_file));
    session_->with_document([&](editor::ScenarioDocument* d) {
      initial_ = d->scenario();
      initial_goal_ids_ = d->ids().goals;
      initial_obstacle_ids_ = d->ids().obstacles;
    });
    if (rec != nullptr) viewer_ = std::make_unique<editor::ScenarioViewer>(rec);
    // Accepted edits (server thread, under the session's lock): queued for the control thread.
    session_->add_listener([this](const editor::ScenarioDocument& d, const net::EditMessage& m) {
      WorldEdit e{d.scenario(), d.ids().goals, d.ids().obstacles, std::string(net::op_name(m.op)), cause_id(d, m),
                  d.revision()};
      std::lock_guard lock(m_);
      view_dirty_ = true;
      if (world_) world_->push(std::move(e));
      else early_.push_back(std::move(e));
    });
    session_->set_view_control([this](const editor::ScenarioDocument&, const net::EditMessage& m) {
      std::lock_guard lock(m_);
      if (m.op == net::Op::kSelect) {
        selected_ = m.id;
        view_dirty_ = true;
      } else {
        measure_ = m.from && m.to ? std::optional(std::pair{Eigen::Vector3d((*m.from)[0], (*m.from)[1], (*m.from)[2]),
                                                            Eigen::Vector3d((*m.to)[0], (*m.to)[1], (*m.to)[2])})
                                  : std::nullopt;
        measure_dirty_ = true;
      }
    });
    handlers = session_->handlers();
    if (options.goals_only) {
      // undo/redo can only reach goal edits: nothing else is ever accepted in this session
      handlers.on_message = [this, inner = std::move(handlers.on_message)](const net::EditMessage& m) {
        std::vector<std::string> goals;
        session_->with_document([&](editor::ScenarioDocument* d) { goals = d->ids().goals; });
        const std::string what = refuse_unless_goal(m, goals);
        if (what.empty()) return inner(m);
        net::ControlReply r;
        r.http_status = 409;
        r.answer = {{"ok", false}, {"error", fmt::format("op: {} refused: {}", what, options_.goals_only_reason)}};
        return r;
      };
    }
  } else if (!options.scenario_file.empty()) {
    // without editing, pages still get the scenario (read-only) in their hello
    const nlohmann::json doc = editor::ScenarioDocument::open(options.scenario_file).to_json();
    handlers.snapshot = [doc] { return doc; };
  }
  on_message_ = handlers.on_message;
  channel_ = std::make_unique<net::ControlChannel>(server, std::move(handlers));
}

net::ControlReply RunChannel::handle(const net::EditMessage& m) {
  if (on_message_) return on_message_(m);
  net::ControlReply r;
  r.http_status = 409;
  r.answer = {{"ok", false}, {"error", "op: no editor in this run"}};
  return r;
}

// The channel goes first: it stops the server, so no callback reaches the session afterwards.
RunChannel::~RunChannel() { channel_.reset(); }

void RunChannel::attach(const Scenario& scenario, RobotBackend* backend, HighLevelPlanner* planner,
                        std::function<ClearanceModel(const Scenario&)> truth) {
  if (!session_) return;
  LiveWorld::Parts parts{backend->editable_world(), planner, std::move(truth)};
  if (!(scenario == initial_)) spdlog::warn("run --edit: the file changed since the run loaded it; edits apply to what the run loaded");
  auto world = std::make_unique<LiveWorld>(scenario, initial_goal_ids_, initial_obstacle_ids_, parts);
  std::lock_guard lock(m_);
  for (WorldEdit& e : early_) world->push(std::move(e));
  early_.clear();
  world_ = std::move(world);
  if (!parts.world && !options_.goals_only) spdlog::warn("run --edit: backend has no editable world; obstacle edits reach the maps only");
}

void RunChannel::add_tick_action(TickHook action) { actions_.push_back(std::move(action)); }

TickHook RunChannel::tick_hook() {
  return [this](double t, NavStep* step) { on_tick(t, step); };
}

void RunChannel::on_tick(double t, NavStep* step) {
  for (const TickHook& a : actions_) a(t, step);
  if (!session_ || !world_) return;
  // the queued edits, at this tick boundary
  const int applied = world_->apply(t, step);
  if (applied > 0) {
    const EditEvent& last = step->result().edits.back();
    channel_->broadcast({{"type", "run"}, {"state", "running"}, {"t", t}, {"replans", step->result().replans},
                         {"edits", step->result().edits.size()}, {"effect", last.effect}});
  }
  // where the robot stands, for the rule "no obstacle on the running robot" (every 0.1 s)
  if (t + 1e-9 >= next_robot_t_ && step->result().trajectory.size() > 0) {
    next_robot_t_ = t + 0.1;
    const Eigen::Vector2d p = step->result().trajectory.back().p_W.head<2>();
    session_->with_document([&](editor::ScenarioDocument* d) { d->set_robot(p, options_.robot_radius); });
  }
  // the viewer (the run's recording is logged on this thread only)
  if (!viewer_) return;
  bool items = false, measure = false;
  std::string selected;
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> line;
  {
    std::lock_guard lock(m_);
    std::swap(items, view_dirty_);
    std::swap(measure, measure_dirty_);
    selected = selected_;
    line = measure_;
  }
  if (items) {
    session_->with_document([&](editor::ScenarioDocument* d) {
      viewer_->show(*d);
      viewer_->select(*d, selected);
    });
  }
  if (measure) viewer_->measure(line);
}

}  // namespace ptnav::app
