#include "app/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "app/config/asset_paths.hpp"
#include "physics/leg_kinematics.hpp"
#include "physics/robot_model.hpp"

namespace ptnav::app::render {

namespace {

using Vec3 = Eigen::Vector3d;
using Color = std::array<float, 3>;

std::array<float, 3> f3(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// Appends triangles to a scene, with flat face normals, and tracks the highest point.
class Builder {
 public:
  explicit Builder(Scene* scene) : s_(scene) {}

  void tri(const Vec3& a, const Vec3& b, const Vec3& c, const Color& col, float grid = 0.0f) {
    Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 1e-14)) return;  // degenerate
    n /= len;
    for (const Vec3* p : {&a, &b, &c}) {
      s_->vertices.push_back(Vertex{f3(*p), f3(n), col, grid});
      s_->z_max = std::max(s_->z_max, p->z());
    }
  }
  // A quad a-b-c-d, counter-clockwise seen from outside.
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Color& col, float grid = 0.0f) {
    tri(a, b, c, col, grid);
    tri(a, c, d, col, grid);
  }
  // A box of half extents h placed by X (box frame -> W).
  void box(const Eigen::Isometry3d& X, const Vec3& h, const Color& col) {
    Vec3 p[8];
    for (int i = 0; i < 8; ++i)
      p[i] = X * Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    quad(p[0], p[2], p[3], p[1], col);  // -z
    quad(p[4], p[5], p[7], p[6], col);  // +z
    quad(p[0], p[1], p[5], p[4], col);  // -y
    quad(p[2], p[6], p[7], p[3], col);  // +y
    quad(p[0], p[4], p[6], p[2], col);  // -x
    quad(p[1], p[3], p[7], p[5], col);  // +x
  }
  // A closed prism of n sides about the frame's z axis, radius r, from z0 to z1 (frame X).
  void prism(const Eigen::Isometry3d& X, double r, double z0, double z1, const Color& col, int n = 24) {
    const Vec3 bot = X * Vec3(0, 0, z0), top = X * Vec3(0, 0, z1);
    for (int k = 0; k < n; ++k) {
      const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
      const Vec3 p0 = X * Vec3(r * std::cos(a0), r * std::sin(a0), z0), p1 = X * Vec3(r * std::cos(a1), r * std::sin(a1), z0);
      const Vec3 q0 = X * Vec3(r * std::cos(a0), r * std::sin(a0), z1), q1 = X * Vec3(r * std::cos(a1), r * std::sin(a1), z1);
      quad(p0, p1, q1, q0, col);
      tri(top, q0, q1, col);
      tri(bot, p1, p0, col);
    }
  }
  // A sphere of radius r at c (a UV sphere, coarse).
  void sphere(const Vec3& c, double r, const Color& col, int rings = 6, int segs = 10) {
    const auto pt = [&](int i, int j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segs;
      return Vec3(c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    };
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segs; ++j) {
        const Vec3 a = pt(i, j), b = pt(i + 1, j), cc = pt(i + 1, j + 1), d = pt(i, j + 1);
        if (i > 0) tri(a, b, d, col);
        if (i + 1 < rings) tri(b, cc, d, col);
      }
  }
  // A flat ribbon of the given width along a polyline, lifted `lift` above the terrain.
  void ribbon(const Scenario& sc, const std::vector<Vec3>& pts, double width, double lift, const Color& col) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Eigen::Vector2d a = pts[i].head<2>(), b = pts[i + 1].head<2>();
      const Eigen::Vector2d d = b - a;
      if (d.norm() < 1e-9) continue;
      const Eigen::Vector2d nrm = Eigen::Vector2d(-d.y(), d.x()).normalized() * (width / 2);
      const double za = terrain_height(sc, a.x(), a.y()) + lift, zb = terrain_height(sc, b.x(), b.y()) + lift;
      const auto v = [](const Eigen::Vector2d& p, double z) { return Vec3(p.x(), p.y(), z); };
      quad(v(a - nrm, za), v(b - nrm, zb), v(b + nrm, zb), v(a + nrm, za), col);
      // a square joint so that bends show no gaps
      const Eigen::Vector2d t = d.normalized() * (width / 2);
      quad(v(b - nrm - t, zb), v(b - nrm + t, zb), v(b + nrm + t, zb), v(b + nrm - t, zb), col);
    }
  }

 private:
  Scene* s_;
};

// The ground over the bounds: tiles where the terrain is flat (z = 0 at every sample) are one quad
// of ground colour; the others are the terrain's height field (terrain_height) sampled on a grid.
void add_ground(Builder* b, const Scenario& sc, const SceneOptions& opt) {
  const Eigen::Vector2d lo = sc.bounds.min, ext = sc.bounds.max - sc.bounds.min;
  const int tx = std::max(1, static_cast<int>(std::ceil(ext.x() / opt.ground_tile - 1e-9)));
  const int ty = std::max(1, static_cast<int>(std::ceil(ext.y() / opt.ground_tile - 1e-9)));
  const int sub = std::max(1, static_cast<int>(std::ceil(opt.ground_tile / opt.terrain_cell - 1e-9)));
  std::vector<double> h(static_cast<std::size_t>((sub + 1) * (sub + 1)));
  for (int i = 0; i < tx; ++i) {
    for (int j = 0; j < ty; ++j) {
      const double x0 = lo.x() + ext.x() * i / tx, x1 = lo.x() + ext.x() * (i + 1) / tx;
      const double y0 = lo.y() + ext.y() * j / ty, y1 = lo.y() + ext.y() * (j + 1) / ty;
      const auto X = [&](int u) { return x0 + (x1 - x0) * u / sub; };
      const auto Y = [&](int v) { return y0 + (y1 - y0) * v / sub; };
      bool flat = true;
      for (int u = 0; u <= sub; ++u)
        for (int v = 0; v <= sub; ++v) {
          const double z = sc.terrain.empty() ? 0.0 : terrain_height(sc, X(u), Y(v));
          h[static_cast<std::size_t>(u * (sub + 1) + v)] = z;
          if (z != 0.0) flat = false;
        }
      if (flat) {
        b->quad(Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0), palette::kGround, 1.0f);
        continue;
      }
      for (int u = 0; u < sub; ++u)
        for (int v = 0; v < sub; ++v) {
          const auto P = [&](int du, int dv) {
            return Vec3(X(u + du), Y(v + dv), h[static_cast<std::size_t>((u + du) * (sub + 1) + v + dv)]);
          };
          const Vec3 a = P(0, 0), bb = P(1, 0), c = P(1, 1), d = P(0, 1);
          // a cell touched by a feature is terrain coloured; an untouched one is ground
          const bool raised = a.z() != 0.0 || bb.z() != 0.0 || c.z() != 0.0 || d.z() != 0.0;
          b->quad(a, bb, c, d, raised ? palette::kTerrain : palette::kGround, 1.0f);
        }
    }
  }
}

// A seven-segment digit of height `size` [m] centred at c, lying flat (facing +z).
void add_digit(Builder* b, int digit, const Vec3& c, double size, const Color& col) {
  // segments a..g: (x0, y0, x1, y1) in a unit cell 0.5 wide, 1 high
  static constexpr double kSeg[7][4] = {{0, 1, 0.5, 1},   {0.5, 0.5, 0.5, 1}, {0.5, 0, 0.5, 0.5}, {0, 0, 0.5, 0},
                                        {0, 0, 0, 0.5},   {0, 0.5, 0, 1},     {0, 0.5, 0.5, 0.5}};
  static constexpr int kMask[10] = {0x3f, 0x06, 0x5b, 0x4f, 0x66, 0x6d, 0x7d, 0x07, 0x7f, 0x6f};
  const double t = 0.12 * size;  // stroke width
  for (int s = 0; s < 7; ++s) {
    if (!(kMask[digit] >> s & 1)) continue;
    const double x0 = c.x() + (kSeg[s][0] - 0.25) * size, y0 = c.y() + (kSeg[s][1] - 0.5) * size;
    const double x1 = c.x() + (kSeg[s][2] - 0.25) * size, y1 = c.y() + (kSeg[s][3] - 0.5) * size;
    const double lx = std::min(x0, x1) - t / 2, hx = std::max(x0, x1) + t / 2;
    const double ly = std::min(y0, y1) - t / 2, hy = std::max(y0, y1) + t / 2;
    b->quad(Vec3(lx, ly, c.z()), Vec3(hx, ly, c.z()), Vec3(hx, hy, c.z()), Vec3(lx, hy, c.z()), col);
  }
}

void add_robot(Builder* b, const physics::RobotModel& model, const std::vector<PlacedLink>& links) {
  for (const PlacedLink& pl : links) {
    const int li = model.find_link(pl.name);
    if (li < 0) continue;
    for (const physics::Shape& sh : model.links[static_cast<std::size_t>(li)].visuals) {
      const Color col{sh.rgba.x(), sh.rgba.y(), sh.rgba.z()};
      const Eigen::Isometry3d X = pl.X_WL * sh.X_LS;
      switch (sh.kind) {
        case physics::Shape::Kind::kBox: b->box(X, sh.size / 2, col); break;
        case physics::Shape::Kind::kSphere: b->sphere(X.translation(), sh.size.x(), col); break;
        case physics::Shape::Kind::kCylinder: b->prism(X, sh.size.x(), -sh.size.z() / 2, sh.size.z() / 2, col, 12); break;
        case physics::Shape::Kind::kMesh:
          for (const Eigen::Vector3i& t : sh.mesh.indices) {
            const auto P = [&](int k) {
              return Vec3(X * sh.mesh_scale.cwiseProduct(sh.mesh.vertices[static_cast<std::size_t>(t(k))]));
            };
            b->tri(P(0), P(1), P(2), col);
          }
          break;
      }
    }
  }
}

}  // namespace

const physics::RobotModel& a1_model() {
  static const physics::RobotModel model =
      physics::load_robot_model(app::source_path("assets/a1/a1.urdf"));
  return model;
}

std::vector<PlacedLink> standing_links(const physics::RobotModel& model, const Scenario& sc) {
  // the trunk at the nominal height above the start (physics::GaitParams::body_height, 0.30 m)
  constexpr double kBodyHeight = 0.30;
  const Eigen::Vector3d s = sc.robot.start;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translate(Vec3(s.x(), s.y(), terrain_height(sc, s.x(), s.y()) + kBodyHeight));
  X_WB.rotate(Eigen::AngleAxisd(s.z(), Vec3::UnitZ()));
  // legs: feet under the hips, by the legs' inverse kinematics (as the simulation spawns the robot)
  std::vector<double> q(model.joints.size(), 0.0);
  try {
    const physics::LegGeometry legs = physics::a1_leg_geometry(model);
    for (int leg = 0; leg < physics::kLegs; ++leg) {
      const auto L = static_cast<std::size_t>(leg);
      const Vec3 foot_B(legs.hip[L].x(), legs.hip[L].y() + legs.side[L] * legs.l_abad, -kBodyHeight + legs.foot_radius);
      Eigen::Vector3d qi;
      (void)physics::leg_inverse_kinematics(legs, leg, foot_B, &qi);
      for (int k = 0; k < 3; ++k) q[static_cast<std::size_t>(legs.joint_index[L * 3 + static_cast<std::size_t>(k)])] = qi[k];
    }
  } catch (const std::exception&) {
    // not an A1: joints at zero
  }
  const std::vector<Eigen::Isometry3d> X = physics::link_world_transforms(model, X_WB, q);
  std::vector<PlacedLink> out;
  for (std::size_t i = 0; i < model.links.size(); ++i) out.push_back({model.links[i].name, X[i]});
  return out;
}

Scene build_scene(const Scenario& sc, const std::vector<TriangleMesh>& meshes, const physics::RobotModel* robot,
                  const SceneOptions& opt, const RunOverlay* overlay) {
  if (!(opt.ground_tile > 0) || !(opt.terrain_cell > 0))
    throw std::invalid_argument("build_scene: ground_tile and terrain_cell must be positive");
  Scene scene;
  scene.bounds = sc.bounds;
  scene.z_max = 0.0;
  Builder b(&scene);

  // ground and terrain
  add_ground(&b, sc, opt);

  // obstacles
  std::size_t mesh_i = 0;
  for (const Obstacle& o : sc.obstacles) {
    if (const auto* box = std::get_if<BoxObstacle>(&o)) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translate(box->center);
      X.rotate(Eigen::AngleAxisd(box->yaw, Vec3::UnitZ()));
      b.box(X, box->size / 2, palette::kBox);
    } else if (const auto* cyl = std::get_if<CylinderObstacle>(&o)) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translate(Vec3(cyl->center.x(), cyl->center.y(), 0.0));
      b.prism(X, cyl->radius, 0.0, cyl->height, palette::kCylinder);
    } else if (std::holds_alternative<MeshObstacle>(o)) {
      if (mesh_i < meshes.size()) {
        const TriangleMesh& m = meshes[mesh_i];
        for (const Eigen::Vector3i& t : m.indices)
          b.tri(m.vertices[static_cast<std::size_t>(t(0))], m.vertices[static_cast<std::size_t>(t(1))],
                m.vertices[static_cast<std::size_t>(t(2))], palette::kMesh);
      }
      ++mesh_i;
    }
  }

  // goals: red discs numbered 1, 2, … in white seven-segment digits
  for (std::size_t i = 0; i < sc.goals.size(); ++i) {
    const Eigen::Vector2d g = sc.goals[i].position;
    const double z = terrain_height(sc, g.x(), g.y());
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translate(Vec3(g.x(), g.y(), z));
    b.prism(X, 0.4, 0.0, 0.04, palette::kGoal);
    const std::string num = std::to_string(i + 1);
    const double size = 0.45, adv = 0.36;
    for (std::size_t k = 0; k < num.size(); ++k) {
      const double off = (static_cast<double>(k) - (static_cast<double>(num.size()) - 1) / 2) * adv;
      add_digit(&b, num[k] - '0', Vec3(g.x() + off, g.y(), z + 0.045), size, palette::kGoalDigit);
    }
  }

  // the robot start: a flat cyan arrow along the start heading
  {
    const Vec3 s = sc.robot.start;
    const double z = terrain_height(sc, s.x(), s.y()) + 0.02, c = std::cos(s.z()), sn = std::sin(s.z());
    const auto P = [&](double fx, double fy) { return Vec3(s.x() + c * fx - sn * fy, s.y() + sn * fx + c * fy, z); };
    b.tri(P(0.7, 0), P(-0.35, 0.35), P(-0.15, 0), palette::kStart);
    b.tri(P(0.7, 0), P(-0.15, 0), P(-0.35, -0.35), palette::kStart);
  }

  // the run: voxels, path, plan, target
  if (overlay) {
    const double hv = overlay->voxel_size / 2.0;
    for (const Eigen::Vector3f& v : overlay->voxels) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translate(v.cast<double>());
      b.box(X, Vec3(hv, hv, hv) * 0.9, palette::kVoxel);
    }
    b.ribbon(sc, overlay->path, 0.10, 0.03, palette::kPath);
    b.ribbon(sc, overlay->plan, 0.08, 0.05, palette::kPlan);
    if (overlay->target) {
      const Eigen::Vector2d t = *overlay->target;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translate(Vec3(t.x(), t.y(), terrain_height(sc, t.x(), t.y())));
      b.prism(X, 0.15, 0.0, 0.5, palette::kTarget, 12);
    }
    scene.robot_pose = overlay->trunk;
  }

  // the robot
  if (robot && opt.robot) {
    if (overlay && !overlay->links.empty()) {
      add_robot(&b, *robot, overlay->links);
    } else {
      const std::vector<PlacedLink> links = standing_links(*robot, sc);
      add_robot(&b, *robot, links);
      if (!scene.robot_pose && !links.empty()) scene.robot_pose = links.front().X_WL;
    }
  }
  if (!scene.robot_pose) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translate(Vec3(sc.robot.start.x(), sc.robot.start.y(), 0.3));
    X.rotate(Eigen::AngleAxisd(sc.robot.start.z(), Vec3::UnitZ()));
    scene.robot_pose = X;
  }
  scene.z_max = std::max(scene.z_max, 0.5);
  return scene;
}

}  // namespace ptnav::app::render
