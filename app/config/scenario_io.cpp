#include "app/config/scenario_io.hpp"
#include "app/config/asset_paths.hpp"
#include "app/config/scenario_items.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <fmt/format.h>

namespace ptnav::app {
namespace {

// Reads a one-key mapping such as `{box: {...}}` and returns the key; `allowed` lists the kinds.
std::string kind_of(const YAML::Node& item, const std::string& file, const std::string& where,
                    const std::string& allowed) {
  if (!item.IsMap() || item.size() != 1 || !item.begin()->first.IsScalar()) {
    throw LoadError(file, line_of(item), where, fmt::format("expected one of {{{}}} with its fields", allowed));
  }
  return item.begin()->first.Scalar();
}

Goal read_goal(const YAML::Node& node, const std::string& file, const std::string& where) {
  const auto v = as_doubles(node, file, where, {2, 3});
  Goal g;
  g.position = {v[0], v[1]};
  if (v.size() == 3) g.yaw = v[2];
  return g;
}

Obstacle read_obstacle(const YAML::Node& item, const std::string& file, const std::string& where) {
  const std::string kind = kind_of(item, file, where, "box, cylinder, mesh");
  if (const std::vector<std::string> kinds{"box", "cylinder", "mesh"}; std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
    throw LoadError(file, line_of(item), where, fmt::format("unknown obstacle kind '{}' (expected box, cylinder or mesh){}", kind, did_you_mean(kind, kinds)));
  }
  MapReader r(item[kind], file, where + "." + kind);
  Obstacle result;
  if (kind == "box") {
    BoxObstacle b;
    r.read("center", &b.center, true);
    r.read("size", &b.size, true);
    r.read("yaw", &b.yaw);
    result = b;
  } else if (kind == "cylinder") {
    CylinderObstacle c;
    r.read("center", &c.center, true);
    r.read("radius", &c.radius, true);
    r.read("height", &c.height, true);
    result = c;
  } else if (kind == "mesh") {
    MeshObstacle m;
    r.read("file", &m.file, true);
    r.read("position", &m.position, true);
    r.read("yaw", &m.yaw);
    r.read("scale", &m.scale);
    result = m;
  } else {
    throw LoadError(file, line_of(item), where, fmt::format("unknown obstacle kind '{}' (expected box, cylinder or mesh){}", kind, did_you_mean(kind, {"box", "cylinder", "mesh"})));
  }
  r.finish();
  return result;
}

TerrainFeature read_terrain(const YAML::Node& item, const std::string& file, const std::string& where) {
  const std::string kind = kind_of(item, file, where, "ramp, plank, rough");
  if (const std::vector<std::string> kinds{"ramp", "plank", "rough"}; std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
    throw LoadError(file, line_of(item), where, fmt::format("unknown terrain kind '{}' (expected ramp, plank or rough){}", kind, did_you_mean(kind, kinds)));
  }
  MapReader r(item[kind], file, where + "." + kind);
  TerrainFeature result;
  if (kind == "ramp" || kind == "plank") {
    Eigen::Vector2d start, end;
    double width = 0, height = 0;
    r.read("start", &start, true);
    r.read("end", &end, true);
    r.read("width", &width, true);
    r.read("height", &height, true);
    if (kind == "ramp") result = Ramp{start, end, width, height};
    else result = Plank{start, end, width, height};
  } else if (kind == "rough") {
    Rough g;
    r.read("min", &g.min, true);
    r.read("max", &g.max, true);
    r.read("amplitude", &g.amplitude, true);
    r.read("wavelength", &g.wavelength, true);
    r.read("seed", &g.seed);
    result = g;
  } else {
    throw LoadError(file, line_of(item), where, fmt::format("unknown terrain kind '{}' (expected ramp, plank or rough){}", kind, did_you_mean(kind, {"ramp", "plank", "rough"})));
  }
  r.finish();
  return result;
}

Disturbance read_disturbance(const YAML::Node& item, const std::string& file, const std::string& where) {
  const std::string kind = kind_of(item, file, where, "kick, drag");
  if (const std::vector<std::string> kinds{"kick", "drag"}; std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
    throw LoadError(file, line_of(item), where, fmt::format("unknown disturbance kind '{}' (expected kick or drag){}", kind, did_you_mean(kind, kinds)));
  }
  MapReader r(item[kind], file, where + "." + kind);
  Disturbance result;
  if (kind == "kick") {
    Kick k;
    r.read("time", &k.time, true);
    r.read("impulse", &k.impulse, true);
    result = k;
  } else if (kind == "drag") {
    Drag d;
    r.read("start", &d.start, true);
    r.read("end", &d.end, true);
    r.read("force", &d.force, true);
    result = d;
  } else {
    throw LoadError(file, line_of(item), where, fmt::format("unknown disturbance kind '{}' (expected kick or drag){}", kind, did_you_mean(kind, {"kick", "drag"})));
  }
  r.finish();
  return result;
}

template <class T, class F>
std::vector<T> read_list(MapReader* r, const std::string& key, F read_item) {
  std::vector<T> out;
  const YAML::Node list = r->child(key);
  if (!list.IsDefined() || list.IsNull()) return out;
  if (!list.IsSequence()) r->fail(key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(read_item(list[i], r->file(), fmt::format("{}[{}]", r->key_path(key), i)));
  }
  return out;
}

// Finds the line of a dotted/indexed field path such as "obstacles[2].box.size" in the document.
int line_of_field(const YAML::Node& root, const std::string& field) {
  YAML::Node node = root;
  int line = line_of(root);
  std::size_t pos = 0;
  while (pos < field.size()) {
    std::size_t end = field.find_first_of(".[", pos);
    if (field[pos] == '[') {
      const std::size_t close = field.find(']', pos);
      const std::size_t idx = std::stoul(field.substr(pos + 1, close - pos - 1));
      if (!node.IsSequence() || idx >= node.size()) break;
      node = node[idx];
      pos = close + 1;
    } else {
      if (field[pos] == '.') ++pos;
      end = field.find_first_of(".[", pos);
      const std::string key = field.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      if (!node.IsMap() || !node[key].IsDefined()) break;
      node = node[key];
      pos = end == std::string::npos ? field.size() : end;
    }
    if (line_of(node)) line = line_of(node);
  }
  return line;
}

void emit_v2(YAML::Emitter* out, const Eigen::Vector2d& v) { emit_vector(out, v.data(), 2); }
void emit_v3(YAML::Emitter* out, const Eigen::Vector3d& v) { emit_vector(out, v.data(), 3); }

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  const YAML::Node root = load_yaml_string(text, file);
  MapReader r(root, file, "");
  Scenario s;
  r.read("name", &s.name, true);
  r.read("description", &s.description);
  if (r.has("bounds")) {
    MapReader b(r.child("bounds"), file, "bounds");
    b.read("min", &s.bounds.min, true);
    b.read("max", &s.bounds.max, true);
    b.finish();
  } else {
    r.child("bounds");
  }
  if (r.has("robot")) {
    MapReader rb(r.child("robot"), file, "robot");
    rb.read("start", &s.robot.start, true);
    rb.finish();
  } else {
    r.child("robot");
  }
  s.goals = read_list<Goal>(&r, "goals", read_goal);
  s.obstacles = read_list<Obstacle>(&r, "obstacles", read_obstacle);
  s.terrain = read_list<TerrainFeature>(&r, "terrain", read_terrain);
  s.disturbances = read_list<Disturbance>(&r, "disturbances", read_disturbance);
  r.finish();
  // Semantic checks, with the line of the failing field.
  const std::string problem = validate(s);
  if (!problem.empty()) {
    const std::string field = problem.substr(0, problem.find(':'));
    throw LoadError(file, line_of_field(root, field), field, problem.substr(problem.find(':') + 2));
  }
  return s;
}

int scenario_field_line(const std::string& path, const std::string& field) {
  try {
    return line_of_field(load_yaml_file(path), field);
  } catch (const std::exception&) {
    return 0;
  }
}

Goal parse_goal_item(const YAML::Node& node, const std::string& file, const std::string& where) {
  return read_goal(node, file, where);
}
Obstacle parse_obstacle_item(const YAML::Node& node, const std::string& file, const std::string& where) {
  return read_obstacle(node, file, where);
}
TerrainFeature parse_terrain_item(const YAML::Node& node, const std::string& file, const std::string& where) {
  return read_terrain(node, file, where);
}
Disturbance parse_disturbance_item(const YAML::Node& node, const std::string& file, const std::string& where) {
  return read_disturbance(node, file, where);
}

Scenario load_scenario(const std::string& path) {
  check_yaml_file(path);
  std::ifstream probe(path);
  if (!probe) throw LoadError(path, 0, "", std::filesystem::exists(path) ? "cannot be read" : "no such file");
  std::ostringstream text;
  text << probe.rdbuf();
  return parse_scenario(text.str(), path);
}

std::string scenario_to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << s.name;
  if (!s.description.empty()) out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << s.description;
  out << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value;
  emit_v2(&out, s.bounds.min);
  out << YAML::Key << "max" << YAML::Value;
  emit_v2(&out, s.bounds.max);
  out << YAML::EndMap;
  out << YAML::Key << "robot" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "start" << YAML::Value;
  emit_v3(&out, s.robot.start);
  out << YAML::EndMap;
  out << YAML::Key << "goals" << YAML::Value << YAML::BeginSeq;
  for (const Goal& g : s.goals) {
    if (g.yaw) {
      const Eigen::Vector3d v(g.position.x(), g.position.y(), *g.yaw);
      emit_v3(&out, v);
    } else {
      emit_v2(&out, g.position);
    }
  }
  out << YAML::EndSeq;
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Obstacle& o : s.obstacles) {
    out << YAML::BeginMap;
    if (const auto* b = std::get_if<BoxObstacle>(&o)) {
      out << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "center" << YAML::Value; emit_v3(&out, b->center);
      out << YAML::Key << "size" << YAML::Value; emit_v3(&out, b->size);
      out << YAML::Key << "yaw" << YAML::Value << format_double(b->yaw);
    } else if (const auto* c = std::get_if<CylinderObstacle>(&o)) {
      out << YAML::Key << "cylinder" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "center" << YAML::Value; emit_v2(&out, c->center);
      out << YAML::Key << "radius" << YAML::Value << format_double(c->radius);
      out << YAML::Key << "height" << YAML::Value << format_double(c->height);
    } else if (const auto* m = std::get_if<MeshObstacle>(&o)) {
      out << YAML::Key << "mesh" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "file" << YAML::Value << YAML::DoubleQuoted << m->file;
      out << YAML::Key << "position" << YAML::Value; emit_v3(&out, m->position);
      out << YAML::Key << "yaw" << YAML::Value << format_double(m->yaw);
      out << YAML::Key << "scale" << YAML::Value << format_double(m->scale);
    }
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "terrain" << YAML::Value << YAML::BeginSeq;
  for (const TerrainFeature& t : s.terrain) {
    out << YAML::BeginMap;
    if (std::holds_alternative<Ramp>(t) || std::holds_alternative<Plank>(t)) {
      const bool ramp = std::holds_alternative<Ramp>(t);
      const Eigen::Vector2d start = ramp ? std::get<Ramp>(t).start : std::get<Plank>(t).start;
      const Eigen::Vector2d end = ramp ? std::get<Ramp>(t).end : std::get<Plank>(t).end;
      const double width = ramp ? std::get<Ramp>(t).width : std::get<Plank>(t).width;
      const double height = ramp ? std::get<Ramp>(t).height : std::get<Plank>(t).height;
      out << YAML::Key << (ramp ? "ramp" : "plank") << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "start" << YAML::Value; emit_v2(&out, start);
      out << YAML::Key << "end" << YAML::Value; emit_v2(&out, end);
      out << YAML::Key << "width" << YAML::Value << format_double(width);
      out << YAML::Key << "height" << YAML::Value << format_double(height);
    } else {
      const Rough& g = std::get<Rough>(t);
      out << YAML::Key << "rough" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "min" << YAML::Value; emit_v2(&out, g.min);
      out << YAML::Key << "max" << YAML::Value; emit_v2(&out, g.max);
      out << YAML::Key << "amplitude" << YAML::Value << format_double(g.amplitude);
      out << YAML::Key << "wavelength" << YAML::Value << format_double(g.wavelength);
      out << YAML::Key << "seed" << YAML::Value << g.seed;
    }
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "disturbances" << YAML::Value << YAML::BeginSeq;
  for (const Disturbance& d : s.disturbances) {
    out << YAML::BeginMap;
    if (const auto* k = std::get_if<Kick>(&d)) {
      out << YAML::Key << "kick" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "time" << YAML::Value << format_double(k->time);
      out << YAML::Key << "impulse" << YAML::Value; emit_v3(&out, k->impulse);
    } else if (const auto* g = std::get_if<Drag>(&d)) {
      out << YAML::Key << "drag" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "start" << YAML::Value << format_double(g->start);
      out << YAML::Key << "end" << YAML::Value << format_double(g->end);
      out << YAML::Key << "force" << YAML::Value; emit_v3(&out, g->force);
    }
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void save_scenario(const Scenario& scenario, const std::string& path) {
  write_file_atomically(path, scenario_to_yaml(scenario));
}

std::string resolve_scenario_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (fs::exists(name_or_path)) return name_or_path;
  const fs::path dir = fs::path(source_path("config/scenarios"));
  const fs::path builtin = dir / (name_or_path + ".yaml");
  if (name_or_path.find('/') == std::string::npos && fs::exists(builtin)) return builtin.string();
  std::vector<std::string> list;
  if (fs::exists(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() == ".yaml") list.push_back(e.path().stem().string());
    }
  }
  std::sort(list.begin(), list.end());
  std::string names;
  for (const std::string& n : list) names += (names.empty() ? "" : ", ") + n;
  throw LoadError(name_or_path, 0, "", fmt::format("no such file or built-in scenario{} (built-ins: {})",
                                                   did_you_mean(name_or_path, list), names));
}

bool is_builtin_scenario(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(fs::path(source_path("config/scenarios")), ec);
  if (ec) return false;
  const fs::path file = fs::weakly_canonical(fs::path(path), ec);
  return !ec && file.parent_path() == dir;
}

}  // namespace ptnav::app
