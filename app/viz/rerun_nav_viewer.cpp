#include "app/viz/rerun_nav_viewer.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/config/asset_paths.hpp"
#include "app/rerun/entities.hpp"
#include "app/viz/terrain_layer.hpp"

namespace ptnav::app {

LinkPoseSource link_pose_source(const RobotBackend* backend) {
  const ArticulatedRobot* articulated = backend ? backend->articulated() : nullptr;
  if (!articulated) return {};
  return [articulated] { return articulated->link_poses(); };
}

namespace rr = ptnav::app::rerun;
namespace ent = ptnav::app::rerun::entities;
namespace col = ptnav::app::rerun::colors;

namespace {

rr::Vec3f v3(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}
rr::Quaternion quat(const Eigen::Quaterniond& q) {
  return {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()), static_cast<float>(q.w())};
}
rr::Quaternion yaw_quat(double yaw) { return quat(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))); }

// Blue (slow) → green → red (fast) for s in [0, 1].
rr::Color speed_color(double s) {
  s = std::clamp(s, 0.0, 1.0);
  const auto u8 = [](double x) { return static_cast<std::uint8_t>(std::clamp(x, 0.0, 1.0) * 255.0); };
  if (s < 0.5) return {u8(0.0), u8(2 * s), u8(1.0 - 2 * s), 255};
  return {u8(2 * (s - 0.5)), u8(1.0 - 2 * (s - 0.5)), u8(0.0), 255};
}

// A closed vertical prism (cylinder approximation) as a mesh.
rr::Mesh3D cylinder_mesh(const CylinderObstacle& c, int n = 20) {
  std::vector<rr::Vec3f> v;
  std::vector<rr::TriangleIndices> f;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    const double x = c.center.x() + c.radius * std::cos(a), y = c.center.y() + c.radius * std::sin(a);
    v.push_back(v3(x, y, 0));
    v.push_back(v3(x, y, c.height));
  }
  const auto N = static_cast<std::uint32_t>(n);
  v.push_back(v3(c.center.x(), c.center.y(), c.height));
  for (std::uint32_t k = 0; k < N; ++k) {
    const std::uint32_t a = 2 * k, b = 2 * ((k + 1) % N);
    f.push_back({a, b, b + 1});
    f.push_back({a, b + 1, a + 1});
    f.push_back({a + 1, b + 1, 2 * N});
  }
  return rr::Mesh3D(std::move(v)).with_triangle_indices(std::move(f)).with_albedo_factor({col::kObstacle});
}

// The terrain surface over a region as a height-field mesh (terrain_height of the scenario).
rr::Mesh3D terrain_mesh(const Scenario& sc, Eigen::Vector2d lo, Eigen::Vector2d hi, double cell) {
  const int nx = std::max(2, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)) + 1);
  std::vector<rr::Vec3f> v;
  std::vector<rr::Color> c;
  std::vector<rr::TriangleIndices> f;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double x = lo.x() + (hi.x() - lo.x()) * i / (nx - 1), y = lo.y() + (hi.y() - lo.y()) * j / (ny - 1);
      const double z = terrain_height(sc, x, y);
      v.push_back(v3(x, y, z));
      const auto shade = static_cast<std::uint8_t>(std::clamp(120.0 + 600.0 * z, 60.0, 230.0));
      c.push_back({shade, static_cast<std::uint8_t>(shade * 0.86), static_cast<std::uint8_t>(shade * 0.73), 255});
    }
  }
  for (int i = 0; i + 1 < nx; ++i) {
    for (int j = 0; j + 1 < ny; ++j) {
      const auto a = static_cast<std::uint32_t>(i * ny + j), b = static_cast<std::uint32_t>((i + 1) * ny + j);
      f.push_back({a, b, b + 1});
      f.push_back({a, b + 1, a + 1});
    }
  }
  return rr::Mesh3D(std::move(v)).with_triangle_indices(std::move(f)).with_vertex_colors(std::move(c));
}

}  // namespace

void log_robot_visuals(rr::RecordingStream* rec, const physics::RobotModel& model) {
  for (const physics::RobotLink& link : model.links) {
    const std::string base = ent::child(ent::kRobotLinks, link.name);
    int k = 0;
    for (const physics::Shape& sh : link.visuals) {
      const std::string path = ent::child(base, fmt::format("visual_{}", k++));
      const rr::Color c{static_cast<std::uint8_t>(255 * sh.rgba.x()), static_cast<std::uint8_t>(255 * sh.rgba.y()),
                        static_cast<std::uint8_t>(255 * sh.rgba.z()), 255};
      const Eigen::Isometry3d& X = sh.X_LS;
      const Eigen::Quaterniond q(X.rotation());
      const Eigen::Vector3d t = X.translation();
      switch (sh.kind) {
        case physics::Shape::Kind::kBox:
          rec->log_static(path, rr::Boxes3D({v3(sh.size.x() / 2, sh.size.y() / 2, sh.size.z() / 2)})
                                    .with_centers({v3(t.x(), t.y(), t.z())})
                                    .with_quaternions({quat(q)})
                                    .with_colors({c})
                                    .with_fill_mode({rr::FillMode::kSolid}));
          break;
        case physics::Shape::Kind::kSphere:
          rec->log_static(path, rr::Points3D({v3(t.x(), t.y(), t.z())})
                                    .with_radii({static_cast<float>(sh.size.x())})
                                    .with_colors({c}));
          break;
        case physics::Shape::Kind::kCylinder:
        case physics::Shape::Kind::kMesh: {
          std::vector<rr::Vec3f> v;
          std::vector<rr::TriangleIndices> f;
          if (sh.kind == physics::Shape::Kind::kMesh) {
            for (const Eigen::Vector3d& p : sh.mesh.vertices) {
              const Eigen::Vector3d w = X * (sh.mesh_scale.cwiseProduct(p));
              v.push_back(v3(w.x(), w.y(), w.z()));
            }
            for (const Eigen::Vector3i& tri : sh.mesh.indices)
              f.push_back({static_cast<std::uint32_t>(tri.x()), static_cast<std::uint32_t>(tri.y()),
                           static_cast<std::uint32_t>(tri.z())});
          } else {  // a 12-sided prism along the shape's z
            const int n = 12;
            const double r = sh.size.x(), h = sh.size.z();
            for (int i = 0; i < n; ++i) {
              const double a = 2 * M_PI * i / n;
              for (double z : {-h / 2, h / 2}) {
                const Eigen::Vector3d w = X * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
                v.push_back(v3(w.x(), w.y(), w.z()));
              }
            }
            for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
              const std::uint32_t a = 2 * i, b = 2 * ((i + 1) % n);
              f.push_back({a, b, b + 1});
              f.push_back({a, b + 1, a + 1});
            }
          }
          if (!f.empty())
            rec->log_static(path, rr::Mesh3D(std::move(v)).with_triangle_indices(std::move(f)).with_albedo_factor({c}));
          break;
        }
      }
    }
  }
}

RerunNavViewer::RerunNavViewer(rr::RecordingStream* rec, LinkPoseSource links) : rec_(rec), links_(std::move(links)) {}

void RerunNavViewer::set_time(double t, std::int64_t step) {
  rec_->set_time_sequence(rr::timelines::kStep, step);
  rec_->set_time_duration_secs(rr::timelines::kSimTime, t);
}

void log_scenario_world(rr::RecordingStream* rec, const Scenario& sc, const std::string& scenario_file, bool items) {
  rec->log_static(ent::kWorld, rr::ViewCoordinates::right_hand_z_up());
  Scenario none;
  const Scenario& shown = items ? sc : none;  // the obstacles and goals drawn here
  // obstacles
  std::vector<rr::Vec3f> half, centers;
  std::vector<rr::Quaternion> quats;
  int n_cyl = 0, n_mesh = 0;
  for (const Obstacle& o : shown.obstacles) {
    if (const auto* b = std::get_if<BoxObstacle>(&o)) {
      half.push_back(v3(b->size.x() / 2, b->size.y() / 2, b->size.z() / 2));
      centers.push_back(v3(b->center.x(), b->center.y(), b->center.z()));
      quats.push_back(yaw_quat(b->yaw));
    } else if (const auto* c = std::get_if<CylinderObstacle>(&o)) {
      rec->log_static(ent::child(ent::kObstacles, fmt::format("cylinder_{}", n_cyl++)), cylinder_mesh(*c));
    } else if (const auto* m = std::get_if<MeshObstacle>(&o)) {
      const std::string path = ent::child(ent::kObstacles, fmt::format("mesh_{}", n_mesh++));
      try {
        const std::string file = resolve_scenario_file(m->file, scenario_file, fmt::format("obstacles[{}].mesh.file", &o - sc.obstacles.data()));
        rec->log_static(path, rr::Asset3D::from_file(file).with_albedo_factor({{60, 140, 60, 255}}));
        rec->log_static(path, rr::Transform3D(v3(m->position.x(), m->position.y(), m->position.z()), yaw_quat(m->yaw))
                                   .with_scale({v3(m->scale, m->scale, m->scale)}));
      } catch (const std::exception& e) {
        spdlog::debug("viewer: mesh '{}' not shown: {}", m->file, e.what());
      }
    }
  }
  if (!half.empty()) {
    rec->log_static(ent::child(ent::kObstacles, "boxes"), rr::Boxes3D(half)
                                                               .with_centers(centers)
                                                               .with_quaternions(quats)
                                                               .with_colors({col::kObstacle})
                                                               .with_fill_mode({rr::FillMode::kSolid}));
  }
  // terrain: the ground as a height field over the bounds, 0.1 m cells (coarser on large open
  // grounds such as the 100 m flat field of `ptnav walk`: at most ~250 cells a side)
  const Eigen::Vector2d extent = sc.bounds.max - sc.bounds.min;
  const double cell = std::max(0.1, extent.maxCoeff() / 250.0);
  rec->log_static(ent::kTerrain, terrain_mesh(sc, sc.bounds.min, sc.bounds.max, cell));
  // goals
  std::vector<rr::Vec3f> goals;
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < shown.goals.size(); ++i) {
    const Eigen::Vector2d g = shown.goals[i].position;
    goals.push_back(v3(g.x(), g.y(), terrain_height(sc, g.x(), g.y()) + 0.05));
    labels.push_back(fmt::format("goal {}", i + 1));
  }
  if (items) rec->log_static(ent::kGoals, rr::Points3D(goals).with_radii({0.15f}).with_colors({col::kGoal}).with_labels(labels));
}

void RerunNavViewer::begin(const Scenario& sc) {
  rec_->log_static(ent::kAbout,
                   rr::TextDocument(fmt::format("# ptnav run: {}\n\n{}\n\n{} goals (green), {} obstacles (orange). "
                                                "The robot (blue) follows the optimised trajectory (coloured by "
                                                "speed, blue slow → red fast) through local targets (magenta, "
                                                "labelled with their prescribed time T). Teal arrows: the PT "
                                                "vector field around the robot. Yellow: the kinodynamic A* path. Grey: occupied voxels of the "
                                                "map. The terrain cost layer (world/map/terrain_cost) shades the "
                                                "ground that costs: pale yellow (cheap) to deep orange (h = 1), "
                                                "crimson where the robot may not stand (slope or step too large).",
                                                sc.name, sc.description, sc.goals.size(), sc.obstacles.size())));
  log_scenario_world(rec_, sc, scenario_file_, items_drawn_);
  // the robot's trunk (A1: 0.267 × 0.194 × 0.114 m, assets/a1/README.md) unless its links are drawn,
  // and its heading, in the base frame
  if (!articulated_)
    rec_->log_static(ent::kRobotBody, rr::Boxes3D({v3(0.1335, 0.097, 0.057)})
                                          .with_colors({col::kRobot})
                                          .with_fill_mode({rr::FillMode::kSolid}));
  rec_->log_static(ent::kRobotHeading, rr::Arrows3D({v3(0.4, 0, 0)}).with_origins({v3(0, 0, 0.08)})
                                           .with_colors({col::kRobot})
                                           .with_radii({0.015f}));
  // series styling
  rec_->log_static(ent::kPlotR, rr::SeriesLines().with_colors({col::kR}).with_names({"r [m]"}));
  rec_->log_static(ent::kPlotDelta, rr::SeriesLines().with_colors({col::kDelta}).with_names({"delta [rad]"}));
  rec_->log_static(ent::kPlotCmdVx, rr::SeriesLines().with_colors({col::kCmdVx}).with_names({"cmd v_x [m/s]"}));
  rec_->log_static(ent::kPlotCmdVy, rr::SeriesLines().with_colors({col::kCmdVy}).with_names({"cmd v_y [m/s]"}));
  rec_->log_static(ent::kPlotCmdWz, rr::SeriesLines().with_colors({col::kCmdWz}).with_names({"cmd omega [rad/s]"}));
  rec_->log_static(ent::kPlotSpeed,
                   rr::SeriesLines().with_colors({{80, 80, 80, 255}}).with_names({"speed [m/s]"}));
}

void RerunNavViewer::frame(const NavFrame& f) {
  step_ = f.step;
  set_time(f.t, f.step);
  const BackendState& s = *f.state;
  rec_->log(ent::kRobot, rr::Transform3D(v3(s.p_WB.x(), s.p_WB.y(), s.p_WB.z()), quat(s.R_WB)));
  if (links_) log_link_poses(rec_, links_());
  // path driven so far (a point every 0.5 s), in pieces of kPathPiecePoints points: each log
  // re-sends only the current piece, so a long run records O(points) rather than O(points^2)
  // (a 30 min run re-logged ~3600 ever longer strips) and holds a bounded buffer; every finished
  // piece stays visible at later times, so the viewer shows the whole path at any time cursor.
  if (f.t - last_path_log_t_ >= 0.5) {
    path_.push_back(v3(s.p_WB.x(), s.p_WB.y(), s.p_WB.z() - 0.2));
    if (path_.size() >= 2)
      rec_->log(ent::child(ent::kRobotPath, fmt::format("{}", path_piece_)),
                rr::LineStrips3D({path_}).with_colors({col::kRobotPath}).with_radii({0.02f}));
    if (path_.size() >= kPathPiecePoints) {  // the next piece starts where this one ends
      const rr::Vec3f last = path_.back();
      path_.clear();
      path_.push_back(last);
      ++path_piece_;
    }
    last_path_log_t_ = f.t;
  }
  // local target with its T
  if (f.target.valid) {
    const double remaining = f.target.T - (f.t - f.target.t0);
    rec_->log(ent::kPlanLocalTarget,
              rr::Points3D({v3(f.target.target_W.x(), f.target.target_W.y(), s.p_WB.z() - 0.1)})
                  .with_radii({0.08f})
                  .with_colors({col::kLocalTarget})
                  .with_labels({fmt::format("T = {:.2f} s ({:+.2f} s left)", f.target.T, remaining)}));
  }
  // PT vector field
  if (!f.field_origins.empty()) {
    std::vector<rr::Vec3f> o, v;
    const double z = s.p_WB.z() - 0.25;
    for (std::size_t i = 0; i < f.field_origins.size(); ++i) {
      o.push_back(v3(f.field_origins[i].x(), f.field_origins[i].y(), z));
      const Eigen::Vector2d d = 0.4 * f.field_vectors[i];  // 1 m/s drawn 0.4 m long
      v.push_back(v3(d.x(), d.y(), 0));
    }
    rec_->log(ent::kField, rr::Arrows3D(v).with_origins(o).with_colors({col::kField}).with_radii({0.01f}));
  }
  // time series
  rec_->log(ent::kPlotR, rr::Scalars(f.diag.r));
  rec_->log(ent::kPlotDelta, rr::Scalars(f.diag.delta));
  rec_->log(ent::kPlotCmdVx, rr::Scalars(f.command.v_x));
  rec_->log(ent::kPlotCmdVy, rr::Scalars(f.command.v_y));
  rec_->log(ent::kPlotCmdWz, rr::Scalars(f.command.omega));
  rec_->log(ent::kPlotSpeed, rr::Scalars(s.v_WB_W.head<2>().norm()));
}

void log_kinodynamic_path(rr::RecordingStream* rec, const std::vector<Eigen::Vector2d>& path) {
  if (path.size() < 2) return;
  std::vector<rr::Vec3f> k;
  for (const Eigen::Vector2d& p : path) k.push_back(v3(p.x(), p.y(), 0.05));
  rec->log(ent::kPlanKinodynamic, rr::LineStrips3D({k}).with_colors({col::kKinodynamic}).with_radii({0.02f}));
}

void log_trajectory(rr::RecordingStream* rec, const Trajectory& tr, double v_max) {
  // the optimised trajectory in short segments coloured by speed
  if (tr.empty()) return;
  const double T = tr.duration();
  const int n = std::clamp(static_cast<int>(T / 0.1), 2, 400);
  std::vector<std::vector<rr::Vec3f>> strips;
  std::vector<rr::Color> colors;
  Eigen::Vector2d prev = tr.position(0);
  for (int i = 1; i <= n; ++i) {
    const double ti = T * i / n;
    const Eigen::Vector2d p = tr.position(ti);
    const double speed = tr.velocity(T * (i - 0.5) / n).norm();
    strips.push_back({v3(prev.x(), prev.y(), 0.08), v3(p.x(), p.y(), 0.08)});
    colors.push_back(speed_color(speed / v_max));
    prev = p;
  }
  rec->log(ent::kPlanTrajectory, rr::LineStrips3D(std::move(strips)).with_colors(std::move(colors)).with_radii({0.035f}));
}

void log_link_poses(rr::RecordingStream* rec, const std::vector<LinkPose>& links) {
  for (const LinkPose& l : links) {
    const std::string path = ent::child(ent::kRobotLinks, l.name);
    rec->log(path, rr::Transform3D(v3(l.p_W.x(), l.p_W.y(), l.p_W.z()), quat(l.R_W)));
  }
}

void RerunNavViewer::plan(double t, const HighLevelResult& r) {
  set_time(t, step_);
  log_kinodynamic_path(rec_, r.kino_path);
  log_trajectory(rec_, r.trajectory, v_max_);
}

void RerunNavViewer::map(double t, const HighLevelResult& r) {
  set_time(t, step_);
  std::vector<rr::Vec3f> pts;
  pts.reserve(r.occupied.size());
  for (const Eigen::Vector3f& p : r.occupied) pts.push_back({p.x(), p.y(), p.z()});
  if (!pts.empty())
    rec_->log(ent::kMapOccupied, rr::Points3D(std::move(pts)).with_radii({0.5f * r.voxel_size}).with_colors({col::kMapOccupied}));
  // the terrain cost layer, at most once per second of sim time, only its changed tiles
  if (r.terrain && t - last_terrain_t_ >= kTerrainPeriod) {
    terrain_.log(rec_, *r.terrain);
    last_terrain_t_ = t;
  }
}

void RerunNavViewer::event(double t, const std::string& level, const std::string& text) {
  set_time(t, step_);
  const std::string lvl = level == "error" ? "ERROR" : level == "warn" ? "WARN" : "INFO";
  rec_->log(ent::kLog, rr::TextLog(fmt::format("[t={:.2f} s] {}", t, text), lvl));
}

void RerunNavViewer::finish() {
  const TerrainCostLayer::Stats& s = terrain_.stats();
  spdlog::debug("viewer: terrain cost layer: {} snapshots, {} tiles, {} cells, {:.1f} kB", s.snapshots, s.tiles,
                s.cells, s.bytes / 1e3);
  rec_->flush();
}

}  // namespace ptnav::app
