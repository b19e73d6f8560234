#include "app/editor/scenario_document.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <regex>

#include <fmt/format.h>

#include "app/config/scenario_io.hpp"
#include "app/config/scenario_items.hpp"

namespace ptnav::app::editor {
namespace {

namespace fs = std::filesystem;
using net::ItemKind;
using net::Op;

nlohmann::json v2(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }
nlohmann::json v3(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

std::string_view obstacle_kind(const Obstacle& o) {
  if (std::holds_alternative<BoxObstacle>(o)) return "box";
  if (std::holds_alternative<CylinderObstacle>(o)) return "cylinder";
  return "mesh";
}
std::string_view terrain_kind(const TerrainFeature& t) {
  if (std::holds_alternative<Ramp>(t)) return "ramp";
  if (std::holds_alternative<Plank>(t)) return "plank";
  return "rough";
}
std::string_view disturbance_kind(const Disturbance& d) { return std::holds_alternative<Kick>(d) ? "kick" : "drag"; }

// Which list an id lives in, and where.
enum class List { kNone, kGoals, kObstacles, kTerrain, kDisturbances };
struct Where {
  List list{List::kNone};
  std::size_t index{0};
};

Where find(const ItemIds& ids, const std::string& id) {
  auto in = [&](const std::vector<std::string>& v, List l) -> std::optional<Where> {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] == id) return Where{l, i};
    }
    return std::nullopt;
  };
  if (auto w = in(ids.goals, List::kGoals)) return *w;
  if (auto w = in(ids.obstacles, List::kObstacles)) return *w;
  if (auto w = in(ids.terrain, List::kTerrain)) return *w;
  if (auto w = in(ids.disturbances, List::kDisturbances)) return *w;
  return {};
}

// A JSON value as a YAML node (JSON is YAML flow syntax), wrapped as {kind: value} when given.
YAML::Node to_yaml(const nlohmann::json& value, std::string_view kind) {
  const std::string text = kind.empty() ? value.dump() : fmt::format("{{\"{}\": {}}}", kind, value.dump());
  return load_yaml_string(text, "value");
}

// A goal value: [x, y], [x, y, yaw] or {"position": [x, y], "yaw": …}.
Goal parse_goal_value(const nlohmann::json& value) {
  nlohmann::json list = value;
  if (value.is_object()) {
    for (const auto& [k, v] : value.items()) {
      if (k != "position" && k != "yaw" && k != "id") throw LoadError("value", 0, "value." + k, "unknown field (expected position, yaw)");
    }
    if (!value.contains("position") || !value["position"].is_array()) throw LoadError("value", 0, "value.position", "required: [x, y]");
    list = value["position"];
    if (value.contains("yaw") && !value["yaw"].is_null()) list.push_back(value["yaw"]);
  }
  return parse_goal_item(to_yaml(list, ""), "value", "value");
}

// Strips an "id" key the page may send back with an item's fields.
nlohmann::json without_id(nlohmann::json value) {
  if (value.is_object()) value.erase("id");
  return value;
}

// Rotates p about c by angle a [rad].
Eigen::Vector2d rotate_about(const Eigen::Vector2d& p, const Eigen::Vector2d& c, double a) {
  const Eigen::Vector2d d = p - c;
  return c + Eigen::Vector2d(std::cos(a) * d.x() - std::sin(a) * d.y(), std::sin(a) * d.x() + std::cos(a) * d.y());
}

}  // namespace

nlohmann::json goal_json(const Goal& g, const std::string& id) {
  nlohmann::json j{{"id", id}, {"position", v2(g.position)}};
  j["yaw"] = g.yaw ? nlohmann::json(*g.yaw) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json obstacle_json(const Obstacle& o, const std::string& id) {
  nlohmann::json j{{"id", id}};
  if (const auto* b = std::get_if<BoxObstacle>(&o)) {
    j["box"] = {{"center", v3(b->center)}, {"size", v3(b->size)}, {"yaw", b->yaw}};
  } else if (const auto* c = std::get_if<CylinderObstacle>(&o)) {
    j["cylinder"] = {{"center", v2(c->center)}, {"radius", c->radius}, {"height", c->height}};
  } else {
    const auto& m = std::get<MeshObstacle>(o);
    j["mesh"] = {{"file", m.file}, {"position", v3(m.position)}, {"yaw", m.yaw}, {"scale", m.scale}};
  }
  return j;
}

nlohmann::json terrain_json(const TerrainFeature& t, const std::string& id) {
  nlohmann::json j{{"id", id}};
  if (const auto* r = std::get_if<Ramp>(&t)) {
    j["ramp"] = {{"start", v2(r->start)}, {"end", v2(r->end)}, {"width", r->width}, {"height", r->height}};
  } else if (const auto* p = std::get_if<Plank>(&t)) {
    j["plank"] = {{"start", v2(p->start)}, {"end", v2(p->end)}, {"width", p->width}, {"height", p->height}};
  } else {
    const auto& g = std::get<Rough>(t);
    j["rough"] = {{"min", v2(g.min)}, {"max", v2(g.max)}, {"amplitude", g.amplitude}, {"wavelength", g.wavelength},
                  {"seed", g.seed}};
  }
  return j;
}

nlohmann::json disturbance_json(const Disturbance& d, const std::string& id) {
  nlohmann::json j{{"id", id}};
  if (const auto* k = std::get_if<Kick>(&d)) {
    j["kick"] = {{"time", k->time}, {"impulse", v3(k->impulse)}};
  } else {
    const auto& g = std::get<Drag>(d);
    j["drag"] = {{"start", g.start}, {"end", g.end}, {"force", v3(g.force)}};
  }
  return j;
}

ScenarioDocument::ScenarioDocument(Scenario scenario, std::string path, std::string folder)
    : path_(std::move(path)), folder_(std::move(folder)) {
  state_.scenario = std::move(scenario);
  for (const Goal& g : state_.scenario.goals) {
    (void)g;
    state_.ids.goals.push_back(new_id("goal"));
  }
  for (const Obstacle& o : state_.scenario.obstacles) state_.ids.obstacles.push_back(new_id(obstacle_kind(o)));
  for (const TerrainFeature& t : state_.scenario.terrain) state_.ids.terrain.push_back(new_id(terrain_kind(t)));
  for (const Disturbance& d : state_.scenario.disturbances) state_.ids.disturbances.push_back(new_id(disturbance_kind(d)));
  if (folder_.empty()) folder_ = path_.empty() ? fs::current_path().string() : fs::absolute(path_).parent_path().string();
  folder_ = fs::weakly_canonical(folder_).string();
  saved_ = state_;
}

namespace {
// The file's bytes, nullopt when it cannot be read (absent).
std::optional<std::string> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

ScenarioDocument ScenarioDocument::open_copy(const std::string& path, const std::string& folder) {
  return ScenarioDocument(load_scenario(path), "", folder);
}

ScenarioDocument ScenarioDocument::open(const std::string& path) {
  // The bytes are read before parsing: a change between the two is then seen at the next save.
  std::optional<std::string> bytes = file_bytes(path);
  ScenarioDocument doc(load_scenario(path), fs::absolute(path).string(), "");
  doc.disk_bytes_ = std::move(bytes);
  return doc;
}

ScenarioDocument ScenarioDocument::empty(const std::string& folder) {
  Scenario s;
  s.name = "untitled";
  ScenarioDocument doc(s, "", folder);
  return doc;
}

std::string ScenarioDocument::new_id(std::string_view kind) { return fmt::format("{}-{}", kind, next_id_++); }

void ScenarioDocument::set_robot(std::optional<Eigen::Vector2d> xy, double radius) {
  robot_xy_ = xy;
  robot_radius_ = radius;
}

EditResult ScenarioDocument::fail(EditStatus status, std::string error) const {
  EditResult r;
  r.status = status;
  r.error = std::move(error);
  r.revision = revision_;
  return r;
}

EditResult ScenarioDocument::commit(State next, std::string id) {
  // One rule set: the reader's validate(); its field names get the item's id added.
  const std::string problem = validate(next.scenario);
  if (!problem.empty()) {
    std::smatch m;
    std::string error = problem;
    static const std::regex item(R"(^(goals|obstacles|terrain|disturbances)\[(\d+)\])");
    if (std::regex_search(problem, m, item)) {
      const std::size_t i = std::stoul(m[2].str());
      const auto& list = m[1] == "goals" ? next.ids.goals : m[1] == "obstacles" ? next.ids.obstacles
                         : m[1] == "terrain" ? next.ids.terrain : next.ids.disturbances;
      if (i < list.size()) error = fmt::format("{} (id {}){}", m[0].str(), list[i], problem.substr(m[0].length()));
    }
    return fail(EditStatus::kBadRequest, error);
  }
  // While the robot stands in the world, a changed obstacle may not land on it.
  if (robot_xy_) {
    for (std::size_t i = 0; i < next.scenario.obstacles.size(); ++i) {
      const std::string& oid = next.ids.obstacles[i];
      const Where before = find(state_.ids, oid);
      const bool same = before.list == List::kObstacles && state_.scenario.obstacles[before.index] == next.scenario.obstacles[i];
      if (!same && footprint_contains(next.scenario.obstacles[i], *robot_xy_, robot_radius_)) {
        return fail(EditStatus::kConflict, fmt::format("obstacles[{}] (id {}): on the robot (it stands at {:.2f}, {:.2f})",
                                                       i, oid, robot_xy_->x(), robot_xy_->y()));
      }
    }
  }
  undo_.push_back(std::move(state_));
  if (undo_.size() > kUndoDepth) undo_.pop_front();
  redo_.clear();
  state_ = std::move(next);
  ++revision_;
  EditResult r;
  r.revision = revision_;
  r.id = std::move(id);
  r.changed = true;
  return r;
}

std::string ScenarioDocument::resolve(const std::string& rel, EditStatus* status, std::string* error) const {
  const fs::path p(rel);
  if (rel.empty()) {
    *status = EditStatus::kBadRequest;
    *error = "path: must not be empty";
    return {};
  }
  if (p.is_absolute() || rel.find('\\') != std::string::npos || rel.find('\0') != std::string::npos) {
    *status = EditStatus::kForbidden;
    *error = fmt::format("path: '{}' must be relative to the scenario's folder", rel);
    return {};
  }
  if (p.extension() != ".yaml" && p.extension() != ".yml") {
    *status = EditStatus::kBadRequest;
    *error = fmt::format("path: '{}' must end in .yaml or .yml", rel);
    return {};
  }
  const fs::path folder(folder_);
  const fs::path target = fs::weakly_canonical(folder / p);
  const auto [f_end, t_it] = std::mismatch(folder.begin(), folder.end(), target.begin(), target.end());
  if (f_end != folder.end() || t_it == target.end()) {
    *status = EditStatus::kForbidden;
    *error = fmt::format("path: '{}' is outside the scenario's folder {}", rel, folder_);
    return {};
  }
  return target.string();
}

EditResult ScenarioDocument::apply(const net::EditMessage& m) {
  try {
    return edit(m);
  } catch (const LoadError& e) {
    return fail(EditStatus::kBadRequest, fmt::format("{}: {}", e.key(), e.reason()));
  } catch (const YAML::Exception& e) {
    return fail(EditStatus::kBadRequest, fmt::format("value: {}", e.what()));
  }
}

EditResult ScenarioDocument::edit(const net::EditMessage& m) {
  State next = state_;
  Scenario& s = next.scenario;
  auto need = [&](const char* what) -> Where {
    const Where w = find(state_.ids, m.id);
    if (w.list == List::kNone) throw std::out_of_range(fmt::format("id: no item '{}'", m.id));
    (void)what;
    return w;
  };
  try {
    switch (m.op) {
      case Op::kAdd: {
        const ItemKind k = *m.kind;
        const std::string kind(net::kind_name(k));
        const nlohmann::json value = without_id(m.value);
        std::string id;
        if (k == ItemKind::kGoal) {
          s.goals.push_back(parse_goal_value(value));
          next.ids.goals.push_back(id = new_id("goal"));
        } else if (k == ItemKind::kBox || k == ItemKind::kCylinder || k == ItemKind::kMesh) {
          s.obstacles.push_back(parse_obstacle_item(to_yaml(value, kind), "value", "value"));
          next.ids.obstacles.push_back(id = new_id(kind));
        } else if (k == ItemKind::kRamp || k == ItemKind::kPlank || k == ItemKind::kRough) {
          s.terrain.push_back(parse_terrain_item(to_yaml(value, kind), "value", "value"));
          next.ids.terrain.push_back(id = new_id(kind));
        } else {
          s.disturbances.push_back(parse_disturbance_item(to_yaml(value, kind), "value", "value"));
          next.ids.disturbances.push_back(id = new_id(kind));
        }
        return commit(std::move(next), id);
      }
      case Op::kUpdate: {
        const Where w = need("update");
        const nlohmann::json value = without_id(m.value);
        if (w.list == List::kGoals) s.goals[w.index] = parse_goal_value(value);
        if (w.list == List::kObstacles) {
          s.obstacles[w.index] = parse_obstacle_item(to_yaml(value, obstacle_kind(s.obstacles[w.index])), "value", "value");
        }
        if (w.list == List::kTerrain) {
          s.terrain[w.index] = parse_terrain_item(to_yaml(value, terrain_kind(s.terrain[w.index])), "value", "value");
        }
        if (w.list == List::kDisturbances) {
          s.disturbances[w.index] =
              parse_disturbance_item(to_yaml(value, disturbance_kind(s.disturbances[w.index])), "value", "value");
        }
        return commit(std::move(next), m.id);
      }
      case Op::kMove: {
        const Where w = need("move");
        const Eigen::Vector2d p(*m.x, *m.y);
        if (w.list == List::kGoals) s.goals[w.index].position = p;
        if (w.list == List::kObstacles) {
          Obstacle& o = s.obstacles[w.index];
          if (auto* b = std::get_if<BoxObstacle>(&o)) b->center.head<2>() = p;
          if (auto* c = std::get_if<CylinderObstacle>(&o)) c->center = p;
          if (auto* me = std::get_if<MeshObstacle>(&o)) me->position.head<2>() = p;
        }
        if (w.list == List::kTerrain) {
          TerrainFeature& t = s.terrain[w.index];
          auto shift = [&](Eigen::Vector2d* a, Eigen::Vector2d* b) {
            const Eigen::Vector2d d = p - 0.5 * (*a + *b);
            *a += d;
            *b += d;
          };
          if (auto* r = std::get_if<Ramp>(&t)) shift(&r->start, &r->end);
          if (auto* pl = std::get_if<Plank>(&t)) shift(&pl->start, &pl->end);
          if (auto* g = std::get_if<Rough>(&t)) shift(&g->min, &g->max);
        }
        if (w.list == List::kDisturbances) return fail(EditStatus::kBadRequest, fmt::format("id: '{}' is a disturbance and has no position", m.id));
        return commit(std::move(next), m.id);
      }
      case Op::kRotate: {
        const Where w = need("rotate");
        const double yaw = *m.yaw;
        if (w.list == List::kGoals) s.goals[w.index].yaw = yaw;
        if (w.list == List::kObstacles) {
          Obstacle& o = s.obstacles[w.index];
          if (std::holds_alternative<CylinderObstacle>(o)) return fail(EditStatus::kBadRequest, fmt::format("id: '{}' is a cylinder and has no yaw", m.id));
          if (auto* b = std::get_if<BoxObstacle>(&o)) b->yaw = yaw;
          if (auto* me = std::get_if<MeshObstacle>(&o)) me->yaw = yaw;
        }
        if (w.list == List::kTerrain) {
          TerrainFeature& t = s.terrain[w.index];
          if (std::holds_alternative<Rough>(t)) return fail(EditStatus::kBadRequest, fmt::format("id: '{}' is a rough patch and has no yaw", m.id));
          auto turn = [&](Eigen::Vector2d* a, Eigen::Vector2d* b) {
            const Eigen::Vector2d c = 0.5 * (*a + *b);
            const double now = std::atan2(b->y() - a->y(), b->x() - a->x());
            *a = rotate_about(*a, c, yaw - now);
            *b = rotate_about(*b, c, yaw - now);
          };
          if (auto* r = std::get_if<Ramp>(&t)) turn(&r->start, &r->end);
          if (auto* pl = std::get_if<Plank>(&t)) turn(&pl->start, &pl->end);
        }
        if (w.list == List::kDisturbances) return fail(EditStatus::kBadRequest, fmt::format("id: '{}' is a disturbance and has no yaw", m.id));
        return commit(std::move(next), m.id);
      }
      case Op::kRemove: {
        const Where w = need("remove");
        auto erase = [&](auto* items, std::vector<std::string>* ids) {
          items->erase(items->begin() + static_cast<std::ptrdiff_t>(w.index));
          ids->erase(ids->begin() + static_cast<std::ptrdiff_t>(w.index));
        };
        if (w.list == List::kGoals) erase(&s.goals, &next.ids.goals);
        if (w.list == List::kObstacles) erase(&s.obstacles, &next.ids.obstacles);
        if (w.list == List::kTerrain) erase(&s.terrain, &next.ids.terrain);
        if (w.list == List::kDisturbances) erase(&s.disturbances, &next.ids.disturbances);
        return commit(std::move(next), m.id);
      }
      case Op::kSetStart:
        s.robot.start = Eigen::Vector3d(*m.x, *m.y, *m.yaw);
        return commit(std::move(next), "");
      case Op::kReorderGoal: {
        const Where w = need("reorder_goal");
        if (w.list != List::kGoals) return fail(EditStatus::kBadRequest, fmt::format("id: '{}' is not a goal", m.id));
        if (*m.index < 0 || *m.index >= static_cast<std::int64_t>(s.goals.size())) {
          return fail(EditStatus::kBadRequest, fmt::format("index: {} is not in 0..{}", *m.index, s.goals.size() - 1));
        }
        const Goal g = s.goals[w.index];
        const std::string gid = next.ids.goals[w.index];
        s.goals.erase(s.goals.begin() + static_cast<std::ptrdiff_t>(w.index));
        next.ids.goals.erase(next.ids.goals.begin() + static_cast<std::ptrdiff_t>(w.index));
        s.goals.insert(s.goals.begin() + *m.index, g);
        next.ids.goals.insert(next.ids.goals.begin() + *m.index, gid);
        return commit(std::move(next), m.id);
      }
      case Op::kUndo:
      case Op::kRedo: {
        auto& from = m.op == Op::kUndo ? undo_ : redo_;
        auto& to = m.op == Op::kUndo ? redo_ : undo_;
        if (from.empty()) return fail(EditStatus::kConflict, m.op == Op::kUndo ? "op: nothing to undo" : "op: nothing to redo");
        to.push_back(std::move(state_));
        state_ = std::move(from.back());
        from.pop_back();
        ++revision_;
        EditResult r;
        r.revision = revision_;
        r.changed = true;
        return r;
      }
      case Op::kSave: {
        std::string target = path_;
        if (!m.path.empty()) {
          EditStatus st{};
          std::string error;
          target = resolve(m.path, &st, &error);
          if (target.empty()) return fail(st, error);
        } else if (target.empty()) {
          return fail(EditStatus::kBadRequest, "path: required (this scenario has no file of its own yet)");
        }
        if (!m.force && target == path_ && disk_bytes_) {
          const std::optional<std::string> now = file_bytes(target);
          if (now && *now != *disk_bytes_) {
            return fail(EditStatus::kConflict,
                        fmt::format("path: {} was changed on disk since this editor read or saved it; load it "
                                    "again to see that change, save to another path, or save with \"force\": "
                                    "true to overwrite it",
                                    target));
          }
        }
        try {
          save_scenario(state_.scenario, target);
        } catch (const std::exception& e) {
          return fail(EditStatus::kIoError, fmt::format("path: {}", e.what()));
        }
        path_ = target;
        saved_ = state_;
        disk_bytes_ = file_bytes(target);
        EditResult r;
        r.revision = revision_;
        r.saved = true;
        return r;
      }
      case Op::kLoad: {
        EditStatus st{};
        std::string error;
        const std::string target = resolve(m.path, &st, &error);
        if (target.empty()) return fail(st, error);
        State n;
        std::optional<std::string> bytes = file_bytes(target);
        try {
          n.scenario = load_scenario(target);
        } catch (const LoadError& e) {
          return fail(EditStatus::kBadRequest, fmt::format("path: {}", e.what()));
        }
        for (const Goal& g : n.scenario.goals) {
          (void)g;
          n.ids.goals.push_back(new_id("goal"));
        }
        for (const Obstacle& o : n.scenario.obstacles) n.ids.obstacles.push_back(new_id(obstacle_kind(o)));
        for (const TerrainFeature& t : n.scenario.terrain) n.ids.terrain.push_back(new_id(terrain_kind(t)));
        for (const Disturbance& d : n.scenario.disturbances) n.ids.disturbances.push_back(new_id(disturbance_kind(d)));
        EditResult r = commit(std::move(n), "");
        if (r.status == EditStatus::kOk) {
          path_ = target;
          saved_ = state_;
          disk_bytes_ = std::move(bytes);
          r.saved = true;
        }
        return r;
      }
      case Op::kNew: {
        State n;
        n.scenario.name = "untitled";
        EditResult r = commit(std::move(n), "");
        if (r.status == EditStatus::kOk) {
          path_.clear();
          disk_bytes_.reset();
          r.saved = true;
        }
        return r;
      }
      case Op::kGet:
      case Op::kRun:
      case Op::kStop:
      case Op::kReset:
      case Op::kSelect:
      case Op::kMeasure:
        return fail(EditStatus::kBadRequest, fmt::format("op: '{}' is not an edit", net::op_name(m.op)));
    }
  } catch (const std::out_of_range& e) {
    return fail(EditStatus::kNotFound, e.what());
  }
  return fail(EditStatus::kBadRequest, "op: unsupported");
}

nlohmann::json ScenarioDocument::to_json() const {
  const Scenario& s = state_.scenario;
  nlohmann::json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["bounds"] = {{"min", v2(s.bounds.min)}, {"max", v2(s.bounds.max)}};
  j["robot"] = {{"start", v3(s.robot.start)}};
  j["goals"] = nlohmann::json::array();
  for (std::size_t i = 0; i < s.goals.size(); ++i) j["goals"].push_back(goal_json(s.goals[i], state_.ids.goals[i]));
  j["obstacles"] = nlohmann::json::array();
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) j["obstacles"].push_back(obstacle_json(s.obstacles[i], state_.ids.obstacles[i]));
  j["terrain"] = nlohmann::json::array();
  for (std::size_t i = 0; i < s.terrain.size(); ++i) j["terrain"].push_back(terrain_json(s.terrain[i], state_.ids.terrain[i]));
  j["disturbances"] = nlohmann::json::array();
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    j["disturbances"].push_back(disturbance_json(s.disturbances[i], state_.ids.disturbances[i]));
  }
  return {{"revision", revision_}, {"dirty", dirty()}, {"path", path_}, {"scenario", j}};
}

}  // namespace ptnav::app::editor
