#include "app/editor/scenario_viewer.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "app/rerun/editor_blueprint.hpp"
#include "app/rerun/entities.hpp"

namespace ptnav::app::editor {
namespace {

namespace rr = ptnav::app::rerun;

rr::Vec3f f3(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

constexpr rr::Color kGroundColor{110, 105, 80, 255};  // khaki: apart from every other hue we draw
constexpr rr::Color kSelectionColor{255, 235, 59, 255};
constexpr rr::Color kMeasureColor{0, 229, 255, 255};
constexpr rr::Color kStartColor{52, 120, 246, 255};

// A box (centre, full size, yaw) as a closed mesh.
rr::Mesh3D box_mesh(const Eigen::Vector3d& c, const Eigen::Vector3d& size, double yaw, rr::Color color) {
  std::vector<rr::Vec3f> v;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  for (int k = 0; k < 8; ++k) {
    const double x = ((k & 1) ? 0.5 : -0.5) * size.x(), y = ((k & 2) ? 0.5 : -0.5) * size.y();
    const double z = ((k & 4) ? 0.5 : -0.5) * size.z();
    v.push_back(f3(c.x() + cy * x - sy * y, c.y() + sy * x + cy * y, c.z() + z));
  }
  std::vector<rr::TriangleIndices> f{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                     {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return rr::Mesh3D(std::move(v)).with_triangle_indices(std::move(f)).with_albedo_factor({color});
}

rr::Mesh3D cylinder_mesh(const CylinderObstacle& c, rr::Color color, int n = 24) {
  std::vector<rr::Vec3f> v;
  std::vector<rr::TriangleIndices> f;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    const double x = c.center.x() + c.radius * std::cos(a), y = c.center.y() + c.radius * std::sin(a);
    v.push_back(f3(x, y, 0));
    v.push_back(f3(x, y, c.height));
  }
  const auto N = static_cast<std::uint32_t>(n);
  v.push_back(f3(c.center.x(), c.center.y(), c.height));
  for (std::uint32_t k = 0; k < N; ++k) {
    const std::uint32_t a = 2 * k, b = 2 * ((k + 1) % N);
    f.push_back({a, b, b + 1});
    f.push_back({a, b + 1, a + 1});
    f.push_back({a + 1, b + 1, 2 * N});
  }
  return rr::Mesh3D(std::move(v)).with_triangle_indices(std::move(f)).with_albedo_factor({color});
}

// A ramp: a wedge rising from 0 at start to height at end.
rr::Mesh3D ramp_mesh(const Ramp& r, rr::Color color) {
  const Eigen::Vector2d d = (r.end - r.start).normalized();
  const Eigen::Vector2d n(-d.y(), d.x());
  const double w = 0.5 * r.width;
  const Eigen::Vector2d a = r.start + w * n, b = r.start - w * n, c = r.end + w * n, e = r.end - w * n;
  std::vector<rr::Vec3f> v{f3(a.x(), a.y(), 0), f3(b.x(), b.y(), 0), f3(c.x(), c.y(), 0), f3(e.x(), e.y(), 0),
                           f3(c.x(), c.y(), r.height), f3(e.x(), e.y(), r.height)};
  std::vector<rr::TriangleIndices> f{{0, 1, 5}, {0, 5, 4}, {2, 4, 5}, {2, 5, 3}, {0, 4, 2}, {1, 3, 5}};
  return rr::Mesh3D(std::move(v)).with_triangle_indices(std::move(f)).with_albedo_factor({color});
}

std::string dump(const nlohmann::json& j) { return j.dump(); }

}  // namespace

std::string item_entity(const ItemIds& ids, const std::string& id) {
  auto has = [&](const std::vector<std::string>& v) { return std::find(v.begin(), v.end(), id) != v.end(); };
  const std::string root(kScenarioRoot);
  if (has(ids.goals)) return root + "/goals/" + id;
  if (has(ids.obstacles)) return root + "/obstacles/" + id;
  if (has(ids.terrain)) return root + "/terrain/" + id;
  if (has(ids.disturbances)) return root + "/disturbances/" + id;
  return {};
}

std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> item_bounds(const ScenarioDocument& doc, const std::string& id) {
  const Scenario& s = doc.scenario();
  const ItemIds& ids = doc.ids();
  for (std::size_t i = 0; i < ids.goals.size(); ++i) {
    if (ids.goals[i] == id) {
      const auto& p = s.goals[i].position;
      return std::pair{Eigen::Vector3d(p.x(), p.y(), 0.15), Eigen::Vector3d(0.3, 0.3, 0.15)};
    }
  }
  for (std::size_t i = 0; i < ids.obstacles.size(); ++i) {
    if (ids.obstacles[i] != id) continue;
    const Obstacle& o = s.obstacles[i];
    if (const auto* b = std::get_if<BoxObstacle>(&o)) {
      const double c = std::abs(std::cos(b->yaw)), sn = std::abs(std::sin(b->yaw));
      const Eigen::Vector3d h(0.5 * (c * b->size.x() + sn * b->size.y()), 0.5 * (sn * b->size.x() + c * b->size.y()),
                              0.5 * b->size.z());
      return std::pair{b->center, h + Eigen::Vector3d::Constant(0.05)};
    }
    if (const auto* cy = std::get_if<CylinderObstacle>(&o)) {
      return std::pair{Eigen::Vector3d(cy->center.x(), cy->center.y(), 0.5 * cy->height),
                       Eigen::Vector3d(cy->radius + 0.05, cy->radius + 0.05, 0.5 * cy->height + 0.05)};
    }
    const auto& m = std::get<MeshObstacle>(o);
    return std::pair{m.position + Eigen::Vector3d(0, 0, 0.5 * m.scale), Eigen::Vector3d::Constant(0.55 * m.scale)};
  }
  for (std::size_t i = 0; i < ids.terrain.size(); ++i) {
    if (ids.terrain[i] != id) continue;
    Eigen::Vector2d lo, hi;
    double h = 0.1;
    if (const auto* r = std::get_if<Ramp>(&s.terrain[i])) {
      lo = r->start.cwiseMin(r->end) - Eigen::Vector2d::Constant(0.5 * r->width);
      hi = r->start.cwiseMax(r->end) + Eigen::Vector2d::Constant(0.5 * r->width);
      h = r->height;
    } else if (const auto* p = std::get_if<Plank>(&s.terrain[i])) {
      lo = p->start.cwiseMin(p->end) - Eigen::Vector2d::Constant(0.5 * p->width);
      hi = p->start.cwiseMax(p->end) + Eigen::Vector2d::Constant(0.5 * p->width);
      h = p->height;
    } else {
      const auto& g = std::get<Rough>(s.terrain[i]);
      lo = g.min;
      hi = g.max;
      h = g.amplitude;
    }
    const Eigen::Vector2d c = 0.5 * (lo + hi), e = 0.5 * (hi - lo);
    return std::pair{Eigen::Vector3d(c.x(), c.y(), 0.5 * h), Eigen::Vector3d(e.x(), e.y(), 0.5 * h + 0.05)};
  }
  return std::nullopt;
}

ScenarioViewer::ScenarioViewer(rerun::RecordingStream* rec) : rec_(rec) {}

ScenarioViewer::ScenarioViewer(std::unique_ptr<rerun::RrdSink> sink) {
  rr::RecordingOptions o;
  o.flush_interval_s = 0.0;  // every edit goes out at once
  own_ = std::make_unique<rr::RecordingStream>("ptnav", "ptnav-edit", o);
  own_->add_sink(std::move(sink));
  own_->send_blueprint("ptnav-edit-blueprint",
                       [&](rr::TuidGenerator* ids) { return rr::editor_blueprint_chunks("ptnav-edit", ids); });
  rec_ = own_.get();
  rec_->log_static(rr::entities::kWorld, rr::ViewCoordinates::right_hand_z_up());
}

void ScenarioViewer::show(const ScenarioDocument& doc) {
  std::lock_guard lock(m_);
  const Scenario& s = doc.scenario();
  const std::string root(kScenarioRoot);
  // The ground, the bounds and the start pose.
  const std::string frame = fmt::format("{} {} {} {} {} {} {}", s.bounds.min.x(), s.bounds.min.y(), s.bounds.max.x(),
                                        s.bounds.max.y(), s.robot.start.x(), s.robot.start.y(), s.robot.start.z());
  if (frame != shown_frame_) {
    const auto& lo = s.bounds.min;
    const auto& hi = s.bounds.max;
    rec_->log_static(kGround, rr::Mesh3D({f3(lo.x(), lo.y(), 0), f3(hi.x(), lo.y(), 0), f3(hi.x(), hi.y(), 0),
                                          f3(lo.x(), hi.y(), 0)})
                                  .with_triangle_indices({{0, 1, 2}, {0, 2, 3}})
                                  .with_vertex_normals({f3(0, 0, 1), f3(0, 0, 1), f3(0, 0, 1), f3(0, 0, 1)})
                                  .with_albedo_factor({kGroundColor}));
    rec_->log_static(root + "/bounds", rr::LineStrips3D({{f3(lo.x(), lo.y(), 0.01), f3(hi.x(), lo.y(), 0.01),
                                                          f3(hi.x(), hi.y(), 0.01), f3(lo.x(), hi.y(), 0.01),
                                                          f3(lo.x(), lo.y(), 0.01)}})
                                           .with_radii({0.02f})
                                           .with_colors({{200, 200, 200, 255}}));
    const double yaw = s.robot.start.z();
    rec_->log_static(root + "/start", rr::Arrows3D({f3(0.6 * std::cos(yaw), 0.6 * std::sin(yaw), 0)})
                                          .with_origins({f3(s.robot.start.x(), s.robot.start.y(), 0.05)})
                                          .with_radii({0.04f})
                                          .with_colors({kStartColor})
                                          .with_labels({"start"}));
    shown_frame_ = frame;
  }
  // Items: log what changed, empty what went away.
  std::set<std::string> now;
  auto put = [&](const std::string& path, Kind kind, const std::string& key, const auto& archetype) {
    now.insert(path);
    auto it = shown_.find(path);
    if (it != shown_.end() && it->second.second == key) return;
    rec_->log_static(path, archetype);
    shown_[path] = {kind, key};
  };
  for (std::size_t i = 0; i < s.goals.size(); ++i) {
    const std::string& id = doc.ids().goals[i];
    const auto& g = s.goals[i];
    const std::string label = fmt::format("goal {}", i + 1);
    put(root + "/goals/" + id, Kind::kPoints, dump(goal_json(g, id)) + label,
        rr::Points3D({f3(g.position.x(), g.position.y(), 0.1)})
            .with_radii({0.2f})
            .with_colors({rr::colors::kGoal})
            .with_labels({label}));
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const std::string& id = doc.ids().obstacles[i];
    const Obstacle& o = s.obstacles[i];
    rr::Mesh3D mesh;
    if (const auto* b = std::get_if<BoxObstacle>(&o)) mesh = box_mesh(b->center, b->size, b->yaw, rr::colors::kObstacle);
    else if (const auto* c = std::get_if<CylinderObstacle>(&o)) mesh = cylinder_mesh(*c, rr::colors::kObstacle);
    else {
      const auto& m = std::get<MeshObstacle>(o);
      mesh = box_mesh(m.position + Eigen::Vector3d(0, 0, 0.5 * m.scale), Eigen::Vector3d::Constant(m.scale), m.yaw,
                      {60, 140, 60, 255});
    }
    put(root + "/obstacles/" + id, Kind::kMesh, dump(obstacle_json(o, id)), mesh);
  }
  for (std::size_t i = 0; i < s.terrain.size(); ++i) {
    const std::string& id = doc.ids().terrain[i];
    const TerrainFeature& t = s.terrain[i];
    rr::Mesh3D mesh;
    if (const auto* r = std::get_if<Ramp>(&t)) mesh = ramp_mesh(*r, rr::colors::kTerrain);
    else if (const auto* p = std::get_if<Plank>(&t)) {
      const Eigen::Vector2d c = 0.5 * (p->start + p->end);
      const double yaw = std::atan2(p->end.y() - p->start.y(), p->end.x() - p->start.x());
      mesh = box_mesh({c.x(), c.y(), 0.5 * p->height}, {(p->end - p->start).norm(), p->width, p->height}, yaw,
                      rr::colors::kTerrain);
    } else {
      const auto& g = std::get<Rough>(t);
      const Eigen::Vector2d c = 0.5 * (g.min + g.max), e = g.max - g.min;
      mesh = box_mesh({c.x(), c.y(), 0.5 * std::max(0.01, g.amplitude)}, {e.x(), e.y(), std::max(0.01, g.amplitude)}, 0.0,
                      {120, 100, 70, 255});
    }
    put(root + "/terrain/" + id, Kind::kMesh, dump(terrain_json(t, id)), mesh);
  }
  for (auto it = shown_.begin(); it != shown_.end();) {
    if (now.contains(it->first)) {
      ++it;
      continue;
    }
    if (it->second.first == Kind::kPoints) rec_->log_static(it->first, rr::Points3D());
    else rec_->log_static(it->first, rr::Mesh3D());
    it = shown_.erase(it);
  }
  // A temporal row at sim_time 0 so that the page can select that timeline.
  rec_->set_time_duration_secs(rr::timelines::kSimTime, 0.0);
  rec_->log(root + "/revision", rr::Scalars(static_cast<double>(doc.revision())));
  rec_->flush();
}

void ScenarioViewer::select(const ScenarioDocument& doc, const std::string& id) {
  std::lock_guard lock(m_);
  const auto b = id.empty() ? std::nullopt : item_bounds(doc, id);
  if (!b) {
    rec_->log_static(kSelection, rr::Boxes3D());
  } else {
    rec_->log_static(kSelection, rr::Boxes3D({f3(b->second.x(), b->second.y(), b->second.z())})
                                     .with_centers({f3(b->first.x(), b->first.y(), b->first.z())})
                                     .with_colors({kSelectionColor})
                                     .with_radii({0.03f})
                                     .with_fill_mode({rr::FillMode::kMajorWireframe}));
  }
  rec_->flush();
}

void ScenarioViewer::measure(std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> line) {
  std::lock_guard lock(m_);
  if (!line) {
    rec_->log_static(kMeasure, rr::LineStrips3D());
  } else {
    const auto& [a, b] = *line;
    rec_->log_static(kMeasure, rr::LineStrips3D({{f3(a.x(), a.y(), a.z() + 0.03), f3(b.x(), b.y(), b.z() + 0.03)}})
                                   .with_radii({0.025f})
                                   .with_colors({kMeasureColor})
                                   .with_labels({fmt::format("{:.2f} m", (b - a).norm())}));
  }
  rec_->flush();
}

}  // namespace ptnav::app::editor
