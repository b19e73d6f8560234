#include "physics/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <thread>

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "physics/heightfield_ray.hpp"
#include "physics/input_error.hpp"
#include "physics/mesh_io.hpp"
#include "physics/trot_controller.hpp"

namespace ptnav::physics {
namespace {

// Collision groups: world geometry, robot links, LiDAR rays.
constexpr int kGroupWorld = 1;
constexpr int kGroupRobot = 2;
constexpr int kGroupRay = 4;
// User index of static bodies: what they are.
constexpr int kTerrain = 0;
constexpr int kObstacle = 1;
// Margin of static convex shapes [m]: small, so surfaces (and LiDAR ranges) are where the scenario says.
constexpr btScalar kStaticMargin = 0.002f;

btVector3 bt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
}
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion bt(const Eigen::Quaterniond& q) {
  return btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()), static_cast<btScalar>(q.z()),
                      static_cast<btScalar>(q.w()));
}
Eigen::Quaterniond eig(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }
btTransform bt(const Eigen::Isometry3d& X) {
  return btTransform(bt(Eigen::Quaterniond(X.linear()).normalized()), bt(Eigen::Vector3d(X.translation())));
}

}  // namespace

struct Simulation::Impl {
  SimParams params;
  Scenario scenario;
  SimPaths paths;
  RobotModel model;
  LegGeometry legs;
  BodyInertia body;
  std::unique_ptr<TrotController> controller;
  std::mt19937_64 rng;

  // Bullet, in construction order (destroyed in reverse by the destructor below).
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btStridingMeshInterface>> meshes;
  std::vector<std::vector<float>> heightfields;
  std::vector<std::unique_ptr<btMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  // Obstacle handle -> its body in `world` and its twin in `ray_world` (both owned above).
  std::map<int, std::pair<btRigidBody*, btCollisionObject*>> obstacle_bodies;
  int next_obstacle_handle{0};
  // The LiDAR's world: the same static geometry, boxes, cylinders and wedges as triangle meshes, so
  // ray casts are exact (plane/triangle intersections) and cheaper than GJK casts on convex shapes.
  std::unique_ptr<btCollisionDispatcher> ray_dispatcher;
  std::unique_ptr<btDbvtBroadphase> ray_broadphase;
  std::unique_ptr<btCollisionWorld> ray_world;
  std::vector<std::unique_ptr<btCollisionObject>> ray_objects;
  // A second LiDAR world for the scan's second thread (LidarParams::threads): a twin of every
  // object of ray_world (the same shapes), kept in step with it by add/move/remove. Bullet's
  // broadphase ray test keeps a traversal stack in the broadphase, so one world serves one thread.
  std::unique_ptr<btCollisionDispatcher> ray_dispatcher2;
  std::unique_ptr<btDbvtBroadphase> ray_broadphase2;
  std::unique_ptr<btCollisionWorld> ray_world2;
  std::map<const btCollisionObject*, std::unique_ptr<btCollisionObject>> ray_twin2;  // ray_world object -> its twin
  double ray_z_max{0.0};  // nothing of the world lies above this height [m]: rays are cut there
  // The terrain heightfields' ray casters (physics/heightfield_ray.hpp): with lidar.terrain_ray_walk
  // their twins are not in ray_world and rays meet them here first, with the same hits.
  std::vector<std::unique_ptr<HeightfieldRay>> heightfield_rays;
  std::unique_ptr<btMultiBody> robot;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> joint_limits;

  // Robot bookkeeping: Bullet link index (-1 = base) of each model link, and back.
  std::vector<int> bullet_link_of_model;          // per model link
  std::array<int, kJoints> bullet_joint{};        // Bullet link index per SDK joint
  std::array<int, kLegs> bullet_foot{};           // Bullet link index of each foot collider
  std::vector<std::uint32_t> obstacle_touch;      // per collider (base + links): bit set of touching

  // Time and state.
  long steps{0};
  double carry{0.0};
  RobotState state;
  std::array<double, kJoints> tau{};
  Eigen::Vector3d drift{0.0, 0.0, 0.0};
  long next_scan_step{0};
  std::optional<LidarScan> pending_scan;
  std::int64_t scans_taken{0};  // scheduled revolutions so far (numbers LidarScan::sequence)
  std::vector<bool> kick_done;
  std::vector<Eigen::Vector3f> ray_dirs;  // sensor-frame unit ray directions, beam-major

  ~Impl() {
    if (!world) return;
    for (auto& c : joint_limits) world->removeMultiBodyConstraint(c.get());
    if (robot) world->removeMultiBody(robot.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    for (auto& b : statics) world->removeRigidBody(b.get());
    heightfield_rays.clear();
    if (ray_world2) {
      for (auto& [o, t] : ray_twin2) ray_world2->removeCollisionObject(t.get());
    }
    ray_twin2.clear();
    ray_world2.reset();
    if (ray_world) {
      for (auto& o : ray_objects) ray_world->removeCollisionObject(o.get());  // (one not in it is skipped)
    }
    ray_objects.clear();
    ray_world.reset();
    joint_limits.clear();
    robot.reset();
    colliders.clear();
    statics.clear();
    world.reset();
  }

  double h() const { return params.physics.step_s; }

  // ---- world geometry ----
  btCollisionShape* keep(std::unique_ptr<btCollisionShape> s) {
    shapes.push_back(std::move(s));
    return shapes.back().get();
  }
  // A static triangle mesh from vertices and triangles (kept alive by this Impl).
  btCollisionShape* trimesh(const std::vector<btVector3>& v, const std::vector<std::array<int, 3>>& t) {
    auto tri = std::make_unique<btTriangleMesh>(true, false);
    for (const auto& f : t) tri->addTriangle(v[static_cast<std::size_t>(f[0])], v[static_cast<std::size_t>(f[1])], v[static_cast<std::size_t>(f[2])]);
    auto shape = std::make_unique<btBvhTriangleMeshShape>(tri.get(), true);
    meshes.push_back(std::move(tri));
    return keep(std::move(shape));
  }
  btCollisionShape* box_mesh(const Eigen::Vector3d& half) {
    std::vector<btVector3> v;
    for (int i = 0; i < 8; ++i) {
      v.push_back(bt(Eigen::Vector3d((i & 4) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 1) ? half.z() : -half.z())));
    }
    return trimesh(v, {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1}, {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}});
  }
  btCollisionShape* cylinder_mesh(double r, double half_h) {
    constexpr int kSides = 64;  // chord error r (1 - cos(pi / 64)) = 0.12 % of r
    std::vector<btVector3> v;
    std::vector<std::array<int, 3>> t;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * M_PI * k / kSides;
      v.push_back(bt(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -half_h)));
      v.push_back(bt(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), half_h)));
    }
    v.push_back(bt(Eigen::Vector3d(0, 0, -half_h)));
    v.push_back(bt(Eigen::Vector3d(0, 0, half_h)));
    for (int k = 0; k < kSides; ++k) {
      const int a = 2 * k, b = 2 * ((k + 1) % kSides);
      t.push_back({a, b, b + 1});
      t.push_back({a, b + 1, a + 1});
      t.push_back({2 * kSides, b, a});
      t.push_back({2 * kSides + 1, a + 1, b + 1});
    }
    return trimesh(v, t);
  }

  // Adds a static body to the physics world and its ray twin (`ray_shape`, or the same shape); the
  // twin joins ray_world unless `in_ray_world` is false (a heightfield cast by HeightfieldRay).
  void add_static(btCollisionShape* shape, const btTransform& X, int kind, int index, btCollisionShape* ray_shape = nullptr,
                  bool in_ray_world = true) {
    auto twin = std::make_unique<btCollisionObject>();
    twin->setCollisionShape(ray_shape ? ray_shape : shape);
    twin->setWorldTransform(X);
    twin->setUserIndex(kind);
    twin->setUserIndex2(index);
    if (in_ray_world) {
      ray_world->addCollisionObject(twin.get(), kGroupWorld, kGroupRay);
      if (ray_world2) {
        auto t2 = std::make_unique<btCollisionObject>();
        t2->setCollisionShape(twin->getCollisionShape());
        t2->setWorldTransform(X);
        t2->setUserIndex(kind);
        t2->setUserIndex2(index);
        ray_world2->addCollisionObject(t2.get(), kGroupWorld, kGroupRay);
        ray_twin2[twin.get()] = std::move(t2);
      }
    }
    if (!shape->isInfinite()) {
      btVector3 lo, hi;
      twin->getCollisionShape()->getAabb(X, lo, hi);
      ray_z_max = std::max(ray_z_max, static_cast<double>(hi.z()));
    }
    ray_objects.push_back(std::move(twin));
    motion_states.push_back(std::make_unique<btDefaultMotionState>(X));
    btRigidBody::btRigidBodyConstructionInfo info(0.0f, motion_states.back().get(), shape);
    auto body_ptr = std::make_unique<btRigidBody>(info);
    body_ptr->setFriction(static_cast<btScalar>(params.physics.friction));
    body_ptr->setRestitution(static_cast<btScalar>(params.physics.restitution));
    body_ptr->setUserIndex(kind);
    body_ptr->setUserIndex2(index);
    world->addRigidBody(body_ptr.get(), kGroupWorld, kGroupRobot | kGroupRay);
    if (kind == kObstacle) obstacle_bodies[index] = {body_ptr.get(), ray_objects.back().get()};
    statics.push_back(std::move(body_ptr));
  }

  // Placement of an obstacle's body (its shape's frame) in W.
  static btTransform obstacle_pose(const Obstacle& o) {
    if (const auto* b = std::get_if<BoxObstacle>(&o)) return yaw_pose(b->center, b->yaw);
    if (const auto* c = std::get_if<CylinderObstacle>(&o))
      return yaw_pose(Eigen::Vector3d(c->center.x(), c->center.y(), 0.5 * c->height), 0.0);
    const auto& m = std::get<MeshObstacle>(o);
    return yaw_pose(m.position, m.yaw);
  }

  // Builds the body (and ray twin) of one obstacle under `handle`; `field` names it in errors.
  void add_obstacle_body(const Obstacle& o, int handle, const std::string& field) {
    if (const auto* b = std::get_if<BoxObstacle>(&o)) {
      if (!(b->size.allFinite() && b->size.minCoeff() > 0 && b->center.allFinite() && std::isfinite(b->yaw)))
        throw std::invalid_argument(field + ": box needs finite values and positive sizes");
      auto box = std::make_unique<btBoxShape>(bt(Eigen::Vector3d(0.5 * b->size)));
      box->setMargin(kStaticMargin);
      add_static(keep(std::move(box)), obstacle_pose(o), kObstacle, handle, box_mesh(0.5 * b->size));
    } else if (const auto* c = std::get_if<CylinderObstacle>(&o)) {
      if (!(std::isfinite(c->radius) && c->radius > 0 && std::isfinite(c->height) && c->height > 0 && c->center.allFinite()))
        throw std::invalid_argument(field + ": cylinder needs finite values and a positive radius and height");
      auto cyl = std::make_unique<btCylinderShapeZ>(bt(Eigen::Vector3d(c->radius, c->radius, 0.5 * c->height)));
      cyl->setMargin(kStaticMargin);
      add_static(keep(std::move(cyl)), obstacle_pose(o), kObstacle, handle, cylinder_mesh(c->radius, 0.5 * c->height));
    } else if (const auto* m = std::get_if<MeshObstacle>(&o)) {
      if (!(m->position.allFinite() && std::isfinite(m->yaw) && std::isfinite(m->scale) && m->scale > 0))
        throw std::invalid_argument(field + ": mesh needs finite values and a positive scale");
      const std::string file = resolve_mesh(m->file, field + ".mesh.file");
      const TriangleMesh tm = load_mesh(file, (paths.scenario_file.empty() ? std::string("<scenario>") : paths.scenario_file) + ": " + field + ".mesh.file");
      auto tri = std::make_unique<btTriangleMesh>(true, false);
      for (const Eigen::Vector3i& t : tm.indices) {
        // bt() gives back the file's float vertex (load_mesh stored it exactly as double).
        auto v = [&](int k) { return bt(tm.vertices[static_cast<std::size_t>(k)]); };
        tri->addTriangle(v(t[0]), v(t[1]), v(t[2]), true);
      }
      auto shape = std::make_unique<btBvhTriangleMeshShape>(tri.get(), true);
      const btScalar sc = static_cast<btScalar>(m->scale);
      shape->setLocalScaling(btVector3(sc, sc, sc));
      meshes.push_back(std::move(tri));
      add_static(keep(std::move(shape)), obstacle_pose(o), kObstacle, handle);
    }
    next_obstacle_handle = std::max(next_obstacle_handle, handle + 1);
  }

  std::pair<btRigidBody*, btCollisionObject*> obstacle_body(int handle, const char* what) const {
    const auto it = obstacle_bodies.find(handle);
    if (it == obstacle_bodies.end())
      throw std::invalid_argument(std::string("Simulation::") + what + ": no obstacle with handle " + std::to_string(handle));
    return it->second;
  }
  static btTransform yaw_pose(const Eigen::Vector3d& p, double yaw) {
    return btTransform(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw)), bt(p));
  }

  // The mesh file named by `field`, through the caller's resolver (app/config/asset_paths.hpp);
  // without one the name is used as given (load_mesh reports a missing file).
  std::string resolve_mesh(const std::string& file, const std::string& field) const {
    return paths.resolve_mesh ? paths.resolve_mesh(file, field) : file;
  }

  void build_world() {
    // Ground: a plane, or, under rough patches, a heightfield framed by four slabs.
    bool has_rough = false;
    Eigen::Vector2d rmin(1e9, 1e9), rmax(-1e9, -1e9);
    double amp = 0.0;
    for (const TerrainFeature& f : scenario.terrain) {
      if (const auto* r = std::get_if<Rough>(&f)) {
        has_rough = true;
        rmin = rmin.cwiseMin(r->min);
        rmax = rmax.cwiseMax(r->max);
        amp += r->amplitude;
      }
    }
    if (!has_rough) {
      add_static(keep(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0f)), btTransform::getIdentity(), kTerrain, -1);
    } else {
      const double cell = 0.04;
      const int nx = static_cast<int>(std::ceil((rmax.x() - rmin.x()) / cell)) + 1;
      const int ny = static_cast<int>(std::ceil((rmax.y() - rmin.y()) / cell)) + 1;
      const double sx = (rmax.x() - rmin.x()) / (nx - 1), sy = (rmax.y() - rmin.y()) / (ny - 1);
      std::vector<float> data(static_cast<std::size_t>(nx) * ny);
      float lo = 0.0f, hi = 0.0f;
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const float z = static_cast<float>(terrain_height(scenario, rmin.x() + i * sx, rmin.y() + j * sy));
          data[static_cast<std::size_t>(j) * nx + i] = z;
          lo = std::min(lo, z);
          hi = std::max(hi, z);
        }
      }
      heightfields.push_back(std::move(data));
      auto hf = std::make_unique<btHeightfieldTerrainShape>(nx, ny, heightfields.back().data(), 1.0f, lo, hi, 2, PHY_FLOAT, false);
      hf->setLocalScaling(btVector3(static_cast<btScalar>(sx), static_cast<btScalar>(sy), 1.0f));
      // Per-chunk height bounds (16 x 16 cells) let a ray skip the chunks it passes above; without
      // them every LiDAR ray over the patch visits each cell under it (70 % of a grassland run's CPU).
      hf->buildAccelerator();
      const Eigen::Vector3d centre(0.5 * (rmin.x() + rmax.x()), 0.5 * (rmin.y() + rmax.y()), 0.5 * (lo + hi));
      const btHeightfieldTerrainShape& hf_shape = *hf;
      const bool walk = params.lidar.terrain_ray_walk;
      add_static(keep(std::move(hf)), btTransform(btQuaternion::getIdentity(), bt(centre)), kTerrain, -1, nullptr, !walk);
      if (walk) heightfield_rays.push_back(std::make_unique<HeightfieldRay>(hf_shape, *ray_objects.back(), nx, ny));
      // The flat ground around the patch: four rectangles at z = 0 as one static triangle mesh
      // (exact for contacts and rays; huge convex boxes make Bullet's convex ray casts inexact).
      const double far = 1000.0;
      auto tri = std::make_unique<btTriangleMesh>(true, false);
      auto rect = [&](double x0, double x1, double y0, double y1) {
        if (x1 - x0 <= 0 || y1 - y0 <= 0) return;
        const btVector3 a(static_cast<btScalar>(x0), static_cast<btScalar>(y0), 0), b(static_cast<btScalar>(x1), static_cast<btScalar>(y0), 0);
        const btVector3 c(static_cast<btScalar>(x1), static_cast<btScalar>(y1), 0), d(static_cast<btScalar>(x0), static_cast<btScalar>(y1), 0);
        tri->addTriangle(a, b, c);
        tri->addTriangle(a, c, d);
      };
      rect(-far, rmin.x(), -far, far);
      rect(rmax.x(), far, -far, far);
      rect(rmin.x(), rmax.x(), -far, rmin.y());
      rect(rmin.x(), rmax.x(), rmax.y(), far);
      auto ground_shape = std::make_unique<btBvhTriangleMeshShape>(tri.get(), true);
      meshes.push_back(std::move(tri));
      add_static(keep(std::move(ground_shape)), btTransform::getIdentity(), kTerrain, -1);
    }

    // Terrain features: ramps (solid wedges), planks (solid boxes down to the ground).
    for (std::size_t i = 0; i < scenario.terrain.size(); ++i) {
      const TerrainFeature& f = scenario.terrain[i];
      if (const auto* r = std::get_if<Ramp>(&f)) {
        const Eigen::Vector2d d = (r->end - r->start).normalized();
        const Eigen::Vector2d n(-d.y(), d.x());
        const Eigen::Vector2d mid = 0.5 * (r->start + r->end);
        auto hull = std::make_unique<btConvexHullShape>();
        const Eigen::Vector2d corners[4] = {r->start + 0.5 * r->width * n, r->start - 0.5 * r->width * n,
                                            r->end + 0.5 * r->width * n, r->end - 0.5 * r->width * n};
        for (int k = 0; k < 4; ++k) {
          hull->addPoint(bt(Eigen::Vector3d(corners[k].x() - mid.x(), corners[k].y() - mid.y(), -0.01)), false);
        }
        hull->addPoint(bt(Eigen::Vector3d(corners[2].x() - mid.x(), corners[2].y() - mid.y(), r->height)), false);
        hull->addPoint(bt(Eigen::Vector3d(corners[3].x() - mid.x(), corners[3].y() - mid.y(), r->height)), false);
        hull->recalcLocalAabb();
        hull->setMargin(kStaticMargin);
        // Wedge faces for the ray twin: points 0-3 bottom (start+, start-, end+, end-), 4-5 top at the end.
        std::vector<btVector3> wv;
        for (int k = 0; k < hull->getNumPoints(); ++k) wv.push_back(hull->getUnscaledPoints()[k]);
        btCollisionShape* wedge = trimesh(wv, {{0, 1, 3}, {0, 3, 2}, {0, 4, 5}, {0, 5, 1}, {2, 3, 5}, {2, 5, 4}, {0, 2, 4}, {1, 5, 3}});
        add_static(keep(std::move(hull)), yaw_pose(Eigen::Vector3d(mid.x(), mid.y(), 0.0), 0.0), kTerrain, static_cast<int>(i), wedge);
      } else if (const auto* p = std::get_if<Plank>(&f)) {
        const Eigen::Vector2d d = p->end - p->start;
        const double len = d.norm();
        const double depth = p->height + 0.05;
        const Eigen::Vector3d half(0.5 * len, 0.5 * p->width, 0.5 * depth);
        auto box = std::make_unique<btBoxShape>(bt(half));
        box->setMargin(kStaticMargin);
        const Eigen::Vector2d mid = 0.5 * (p->start + p->end);
        add_static(keep(std::move(box)), yaw_pose(Eigen::Vector3d(mid.x(), mid.y(), p->height - 0.5 * depth), std::atan2(d.y(), d.x())),
                   kTerrain, static_cast<int>(i), box_mesh(half));
      }
    }

    // Obstacles (handle = index).
    for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
      add_obstacle_body(scenario.obstacles[i], static_cast<int>(i), "obstacles[" + std::to_string(i) + "]");
  }

  // ---- the robot ----
  btCollisionShape* link_shape(const RobotLink& link) {
    if (link.collisions.empty()) return nullptr;
    auto make = [&](const Shape& s) -> btCollisionShape* {
      switch (s.kind) {
        case Shape::Kind::kBox: return keep(std::make_unique<btBoxShape>(bt(Eigen::Vector3d(0.5 * s.size))));
        case Shape::Kind::kCylinder: return keep(std::make_unique<btCylinderShapeZ>(bt(Eigen::Vector3d(s.size.x(), s.size.y(), 0.5 * s.size.z()))));
        case Shape::Kind::kSphere: return keep(std::make_unique<btSphereShape>(static_cast<btScalar>(s.size.x())));
        case Shape::Kind::kMesh: {
          auto hull = std::make_unique<btConvexHullShape>();
          for (const Eigen::Vector3d& v : s.mesh.vertices) {
            hull->addPoint(bt(Eigen::Vector3d(v.cwiseProduct(s.mesh_scale))), false);
          }
          hull->recalcLocalAabb();
          return keep(std::move(hull));
        }
      }
      return nullptr;
    };
    // Shapes are placed relative to the link's centre of mass (Bullet's link frame).
    if (link.collisions.size() == 1 && link.collisions[0].X_LS.linear().isIdentity(1e-12) &&
        (link.collisions[0].X_LS.translation() - link.com).norm() < 1e-12) {
      return make(link.collisions[0]);
    }
    auto compound = std::make_unique<btCompoundShape>();
    for (const Shape& s : link.collisions) {
      Eigen::Isometry3d X = s.X_LS;
      X.translation() -= link.com;
      compound->addChildShape(bt(X), make(s));
    }
    return keep(std::move(compound));
  }

  void build_robot(const Eigen::Vector3d& start) {
    const int n_links = static_cast<int>(model.links.size()) - 1;
    const RobotLink& base = model.links[0];
    auto diag = [](const RobotLink& l) {
      Eigen::Vector3d d = l.inertia.diagonal().cwiseMax(1e-7);  // products of inertia are dropped (all < 1% here)
      return bt(d);
    };
    robot = std::make_unique<btMultiBody>(n_links, static_cast<btScalar>(std::max(base.mass, 1e-3)), diag(base), false, false);
    bullet_link_of_model.assign(model.links.size(), -1);
    for (int i = 1; i <= n_links; ++i) {
      const RobotLink& l = model.links[static_cast<std::size_t>(i)];
      const RobotJoint& j = model.joints[static_cast<std::size_t>(l.joint)];
      const RobotLink& p = model.links[static_cast<std::size_t>(l.parent)];
      bullet_link_of_model[static_cast<std::size_t>(i)] = i - 1;
      const btQuaternion rot = bt(Eigen::Quaterniond(j.X_PJ.linear().transpose()).normalized());
      const btVector3 parent_to_pivot = bt(Eigen::Vector3d(j.X_PJ.translation() - p.com));
      const btVector3 pivot_to_com = bt(l.com);
      const btScalar mass = static_cast<btScalar>(std::max(l.mass, 1e-3));
      if (j.type == RobotJoint::Type::kRevolute) {
        robot->setupRevolute(i - 1, mass, diag(l), l.parent - 1, rot, bt(j.axis), parent_to_pivot, pivot_to_com, true);
      } else {
        robot->setupFixed(i - 1, mass, diag(l), l.parent - 1, rot, parent_to_pivot, pivot_to_com);
      }
    }
    robot->finalizeMultiDof();
    robot->setHasSelfCollision(false);
    robot->setUseGyroTerm(true);
    robot->setLinearDamping(0.0f);
    robot->setAngularDamping(0.0f);
    robot->setCanSleep(false);
    world->addMultiBody(robot.get(), kGroupRobot, kGroupWorld);
    for (int i = 0; i < kJoints; ++i) bullet_joint[i] = model.joints[legs.joint_index[i]].child - 1;
    for (int leg = 0; leg < kLegs; ++leg) bullet_foot[leg] = legs.foot_link[leg] - 1;

    // Initial pose: standing at the nominal height above the terrain under the start point.
    const double yaw = start.z();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double ground = terrain_height(scenario, start.x(), start.y());
    const double height = params.start_crouched ? 0.12 : params.gait.body_height;
    const Eigen::Vector3d p_WB(start.x(), start.y(), ground + height + 0.002);
    std::array<double, kJoints> q0{};
    for (int leg = 0; leg < kLegs; ++leg) {
      const Eigen::Vector3d foot_B(legs.hip[leg].x(), legs.hip[leg].y() + legs.side[leg] * legs.l_abad, -height + legs.foot_radius);
      Eigen::Vector3d q;
      leg_inverse_kinematics(legs, leg, foot_B, &q);
      for (int k = 0; k < 3; ++k) q0[leg * 3 + k] = q[k];
    }
    {
      // The balance controller's lumped inertia is that of the nominal stance.
      std::array<double, kJoints> qn{};
      for (int leg = 0; leg < kLegs; ++leg) {
        Eigen::Vector3d q;
        leg_inverse_kinematics(legs, leg, Eigen::Vector3d(legs.hip[leg].x(), legs.hip[leg].y() + legs.side[leg] * legs.l_abad,
                                                          -params.gait.body_height + legs.foot_radius), &q);
        for (int k = 0; k < 3; ++k) qn[leg * 3 + k] = q[k];
      }
      body = compute_body_inertia(model, legs, qn);
    }
    robot->setBaseWorldTransform(btTransform(bt(Eigen::Quaterniond(R)), bt(Eigen::Vector3d(p_WB + R * base.com))));
    robot->setBaseVel(btVector3(0, 0, 0));
    robot->setBaseOmega(btVector3(0, 0, 0));
    for (int i = 0; i < kJoints; ++i) {
      robot->setJointPos(bullet_joint[i], static_cast<btScalar>(q0[i]));
      robot->setJointVel(bullet_joint[i], 0.0f);
    }

    // Colliders: one per link, robot group, touching only the world.
    colliders.clear();
    for (int i = 0; i <= n_links; ++i) {
      btCollisionShape* shape = link_shape(model.links[static_cast<std::size_t>(i)]);
      if (!shape) continue;
      auto col = std::make_unique<btMultiBodyLinkCollider>(robot.get(), i - 1);
      col->setCollisionShape(shape);
      col->setFriction(1.0f);
      col->setRestitution(1.0f);
      col->setUserIndex(-1);
      if (i == 0) robot->setBaseCollider(col.get());
      else robot->getLink(i - 1).m_collider = col.get();
      world->addCollisionObject(col.get(), kGroupRobot, kGroupWorld);
      colliders.push_back(std::move(col));
    }
    btAlignedObjectArray<btQuaternion> w2l;
    btAlignedObjectArray<btVector3> origin;
    robot->forwardKinematics(w2l, origin);
    robot->updateCollisionObjectWorldTransforms(w2l, origin);

    // Joint limits as constraints; motors are plain torques applied each step.
    for (int i = 0; i < kJoints; ++i) {
      const RobotJoint& j = model.joints[legs.joint_index[i]];
      auto c = std::make_unique<btMultiBodyJointLimitConstraint>(robot.get(), bullet_joint[i], static_cast<btScalar>(j.lower),
                                                                 static_cast<btScalar>(j.upper));
      world->addMultiBodyConstraint(c.get());
      joint_limits.push_back(std::move(c));
    }
    obstacle_touch.assign(static_cast<std::size_t>(n_links) + 1, 0u);
  }

  // ---- state ----
  ControllerInput controller_input() const {
    ControllerInput in;
    in.p_WB = state.p_WB;
    in.R_WB = state.q_WB.toRotationMatrix();
    in.v_WB = state.v_WB;
    in.w_WB = state.w_WB;
    in.q = state.q;
    in.qd = state.qd;
    in.contact = state.foot_contact;
    return in;
  }

  void read_state() {
    const Eigen::Quaterniond q = eig(robot->getWorldToBaseRot().inverse()).normalized();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Vector3d com_W = R * model.links[0].com;
    state.q_WB = q;
    state.p_WB = eig(robot->getBasePos()) - com_W;
    state.w_WB = eig(robot->getBaseOmega());
    state.v_WB = eig(robot->getBaseVel()) - state.w_WB.cross(com_W);
    state.v_B = R.transpose() * state.v_WB;
    state.w_B = R.transpose() * state.w_WB;
    state.yaw = std::atan2(R(1, 0), R(0, 0));
    state.pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    state.roll = std::atan2(R(2, 1), R(2, 2));
    for (int i = 0; i < kJoints; ++i) {
      state.q[i] = robot->getJointPos(bullet_joint[i]);
      state.qd[i] = robot->getJointVel(bullet_joint[i]);
    }
    for (int leg = 0; leg < kLegs; ++leg) {
      const Eigen::Vector3d ql(state.q[leg * 3], state.q[leg * 3 + 1], state.q[leg * 3 + 2]);
      state.foot_W[leg] = state.p_WB + R * foot_position(legs, leg, ql);
    }
    state.tau = tau;
    state.time = static_cast<double>(steps) * h();
    state.trotting = controller->trotting();
    state.standing_up = controller->standing_up();
    state.torque_saturations = controller->torque_saturations();
  }

  void read_contacts() {
    state.foot_contact.fill(false);
    std::vector<std::uint32_t> touch(obstacle_touch.size(), 0u);
    bool trunk_on_ground = false;
    const int n = dispatcher->getNumManifolds();
    for (int m = 0; m < n; ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      if (manifold->getNumContacts() == 0) continue;
      bool close = false;
      for (int k = 0; k < manifold->getNumContacts(); ++k) {
        if (manifold->getContactPoint(k).getDistance() < 0.002f) close = true;
      }
      if (!close) continue;
      const btCollisionObject* a = manifold->getBody0();
      const btCollisionObject* b = manifold->getBody1();
      const btMultiBodyLinkCollider* link = btMultiBodyLinkCollider::upcast(a);
      const btCollisionObject* other = b;
      if (!link) {
        link = btMultiBodyLinkCollider::upcast(b);
        other = a;
      }
      if (!link || btMultiBodyLinkCollider::upcast(other)) continue;
      const int li = link->m_link;
      for (int leg = 0; leg < kLegs; ++leg) {
        if (li == bullet_foot[leg]) state.foot_contact[leg] = true;
      }
      if (other->getUserIndex() == kObstacle) {
        touch[static_cast<std::size_t>(li + 1)] |= 1u << (static_cast<unsigned>(other->getUserIndex2()) % 32u);
      } else if (li == -1) {
        trunk_on_ground = true;
      }
    }
    bool any = false;
    for (std::size_t i = 0; i < touch.size(); ++i) {
      const std::uint32_t onsets = touch[i] & ~obstacle_touch[i];
      state.collisions += __builtin_popcount(onsets);
      any = any || touch[i] != 0u;
    }
    obstacle_touch = touch;
    state.obstacle_contact = any;
    if (trunk_on_ground || std::abs(state.roll) > params.physics.fallen_tilt_rad ||
        std::abs(state.pitch) > params.physics.fallen_tilt_rad) {
      state.fallen = true;
    }
  }

  void update_estimate() {
    BaseEstimate& e = state.estimate;
    e.position = state.p_WB;
    e.yaw = state.yaw;
    e.v_B = state.v_B;
    e.w_B = state.w_B;
    const NoiseParams& np = params.noise;
    if (!np.enabled) return;
    std::normal_distribution<double> unit(0.0, 1.0);
    const double sd = np.drift_stddev * std::sqrt(h());
    drift.x() += sd * unit(rng);
    drift.y() += sd * unit(rng);
    e.position += drift + np.position_stddev * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    e.yaw = std::remainder(e.yaw + np.yaw_stddev * unit(rng), 2.0 * M_PI);
    e.v_B += np.velocity_stddev * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    e.w_B += np.velocity_stddev * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  }

  // ---- one physics step ----
  void single_step() {
    const double t = static_cast<double>(steps) * h();
    robot->clearForcesAndTorques();
    // Disturbances on the trunk: a kick is an impulse delivered within one step.
    for (std::size_t i = 0; i < scenario.disturbances.size(); ++i) {
      const Disturbance& d = scenario.disturbances[i];
      if (const auto* k = std::get_if<Kick>(&d)) {
        if (!kick_done[i] && t + 0.5 * h() >= k->time) {
          robot->addBaseForce(bt(Eigen::Vector3d(k->impulse / h())));
          kick_done[i] = true;
        }
      } else if (const auto* g = std::get_if<Drag>(&d)) {
        if (t + 0.5 * h() >= g->start && t + 0.5 * h() < g->end) robot->addBaseForce(bt(g->force));
      }
    }
    tau = controller->update(controller_input(), h());
    for (int i = 0; i < kJoints; ++i) robot->addJointTorque(bullet_joint[i], static_cast<btScalar>(tau[i]));
    world->stepSimulation(static_cast<btScalar>(h()), 0, static_cast<btScalar>(h()));
    ++steps;
    read_state();
    read_contacts();
    update_estimate();
    if (params.lidar.enabled && steps >= next_scan_step) {
      pending_scan = scan();
      pending_scan->sequence = ++scans_taken;
      next_scan_step = steps + std::max<long>(1, std::lround(1.0 / (params.lidar.rate_hz * h())));
    }
  }

  // ---- LiDAR ----
  void make_rays() {
    const LidarParams& lp = params.lidar;
    ray_dirs.clear();
    for (int b = 0; b < lp.beams; ++b) {
      const double el = (lp.beams == 1 ? 0.5 * (lp.fov_up_deg + lp.fov_down_deg)
                                        : lp.fov_down_deg + (lp.fov_up_deg - lp.fov_down_deg) * b / (lp.beams - 1)) * M_PI / 180.0;
      for (int k = 0; k < lp.samples_per_rev; ++k) {
        const double az = 2.0 * M_PI * k / lp.samples_per_rev;
        ray_dirs.emplace_back(static_cast<float>(std::cos(el) * std::cos(az)), static_cast<float>(std::cos(el) * std::sin(az)),
                              static_cast<float>(std::sin(el)));
      }
    }
  }

  double ray(const btCollisionWorld& rw, const btVector3& from, const btVector3& to) const {
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    cb.m_collisionFilterGroup = kGroupRay;
    cb.m_collisionFilterMask = kGroupWorld;
    // (Only heightfields and meshes are left to cast against; GJK for any convex shape, since
    // Bullet's default sub-simplex cast stops within ~1 cm.)
    cb.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
    // The terrain first; its closest fraction then bounds the rest, which Bullet casts. The result is
    // the smallest fraction over all bodies, as one rayTest over all of them gives.
    btScalar terrain = 1.0f;
    bool terrain_hit = false;
    for (const auto& hf : heightfield_rays) terrain_hit |= hf->cast(from, to, cb.m_flags, &terrain);
    cb.m_closestHitFraction = terrain;
    rw.rayTest(from, to, cb);
    if (!cb.hasHit() && !terrain_hit) return std::numeric_limits<double>::infinity();
    return static_cast<double>(cb.m_closestHitFraction) * static_cast<double>((to - from).length());
  }

  LidarScan scan() const {
    const LidarParams& lp = params.lidar;
    LidarScan s;
    s.stamp = state.time;
    const Eigen::Matrix3d R = state.q_WB.toRotationMatrix();
    s.origin_W = state.p_WB + R * Eigen::Vector3d(lp.mount_x, lp.mount_y, lp.mount_z);
    s.R_WS = state.q_WB;
    s.beams = lp.beams;
    s.samples_per_rev = lp.samples_per_rev;
    s.ranges.resize(ray_dirs.size());
    const Eigen::Matrix3f Rf = R.cast<float>();
    const Eigen::Vector3f o = s.origin_W.cast<float>();
    // Rays [begin, end) against `rw`: ranges, and the hit point of each ray that hit.
    std::vector<Eigen::Vector3d> hit(ray_dirs.size());
    auto cast = [&](const btCollisionWorld& rw, std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const Eigen::Vector3f d = Rf * ray_dirs[i];
        const Eigen::Vector3f a = o + d * static_cast<float>(lp.range_min);
        // A rising ray meets nothing above ray_z_max: cut it there (the result is the same, the cast cheaper).
        double reach = lp.range_max;
        if (d.z() > 1e-6f) reach = std::clamp((ray_z_max + 0.01 - o.z()) / d.z(), lp.range_min, lp.range_max);
        const Eigen::Vector3f b = o + d * static_cast<float>(reach);
        const double r = ray(rw, btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()));
        if (std::isfinite(r)) {
          const double range = r + lp.range_min;
          s.ranges[i] = static_cast<float>(range);
          hit[i] = (o + d * static_cast<float>(range)).cast<double>();  // float sum, stored exactly
        } else {
          s.ranges[i] = std::numeric_limits<float>::infinity();
        }
      }
    };
    const std::size_t n = ray_dirs.size();
    if (ray_world2 && n >= 64) {
      const std::size_t half = n / 2;
      std::thread second([&] { cast(*ray_world2, 0, half); });
      cast(*ray_world, half, n);
      second.join();
    } else {
      cast(*ray_world, 0, n);
    }
    s.points_W.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(s.ranges[i])) s.points_W.push_back(hit[i]);
    return s;
  }
};

Simulation::Simulation(const Scenario& scenario, const SimParams& params, std::uint64_t seed, const SimPaths& paths)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const std::string scenario_problem = validate(scenario);
  if (!scenario_problem.empty()) throw std::invalid_argument("invalid scenario: " + scenario_problem);
  const std::string param_problem = validate_sim_params(params);
  if (!param_problem.empty()) throw std::invalid_argument("invalid simulation parameters: " + param_problem);
  s.params = params;
  s.scenario = scenario;
  s.paths = paths;
  s.rng.seed(seed);
  s.model = load_robot_model(paths.urdf_file);
  s.legs = a1_leg_geometry(s.model);

  s.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.collision_config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.solver = std::make_unique<btMultiBodyConstraintSolver>();
  s.world = std::make_unique<btMultiBodyDynamicsWorld>(s.dispatcher.get(), s.broadphase.get(), s.solver.get(), s.collision_config.get());
  s.world->setGravity(btVector3(0, 0, static_cast<btScalar>(-params.physics.gravity)));
  s.world->getSolverInfo().m_numIterations = params.physics.solver_iterations;
  s.world->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  s.ray_dispatcher = std::make_unique<btCollisionDispatcher>(s.collision_config.get());
  s.ray_broadphase = std::make_unique<btDbvtBroadphase>();
  s.ray_world = std::make_unique<btCollisionWorld>(s.ray_dispatcher.get(), s.ray_broadphase.get(), s.collision_config.get());
  if (params.lidar.enabled && params.lidar.threads >= 2) {
    s.ray_dispatcher2 = std::make_unique<btCollisionDispatcher>(s.collision_config.get());
    s.ray_broadphase2 = std::make_unique<btDbvtBroadphase>();
    s.ray_world2 = std::make_unique<btCollisionWorld>(s.ray_dispatcher2.get(), s.ray_broadphase2.get(), s.collision_config.get());
  }
  s.build_world();
  s.build_robot(scenario.robot.start);
  s.controller = std::make_unique<TrotController>(params.gait, params.limits, s.legs, s.body, params.physics.gravity);
  s.kick_done.assign(scenario.disturbances.size(), false);
  s.make_rays();
  s.read_state();
  s.update_estimate();
  s.controller->reset(s.controller_input());
  s.state.standing_up = s.controller->standing_up();
  s.state.command.setZero();
}

Simulation::~Simulation() = default;

CommandStatus Simulation::set_command(double vx, double vy, double wz) {
  Impl& s = *impl_;
  if (!std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(wz)) {
    ++s.state.commands_rejected;
    return CommandStatus::kRejected;
  }
  const CommandLimits& l = s.params.limits;
  const Eigen::Vector3d raw(vx, vy, wz);
  const Eigen::Vector3d c(std::clamp(vx, -l.vx_max, l.vx_max), std::clamp(vy, -l.vy_max, l.vy_max), std::clamp(wz, -l.wz_max, l.wz_max));
  s.state.command = c;
  s.controller->set_command(c);
  if (c != raw) {
    ++s.state.commands_clamped;
    return CommandStatus::kClamped;
  }
  return CommandStatus::kAccepted;
}

void Simulation::step(double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) throw std::invalid_argument("Simulation::step: dt must be finite and >= 0, got " + std::to_string(dt));
  Impl& s = *impl_;
  s.carry += dt;
  const long n = static_cast<long>(std::floor(s.carry / s.h() + 1e-9));
  s.carry -= static_cast<double>(n) * s.h();
  if (s.carry < 0.0) s.carry = 0.0;
  for (long i = 0; i < n; ++i) s.single_step();
}

const RobotState& Simulation::state() const { return impl_->state; }
double Simulation::time() const { return impl_->state.time; }

int Simulation::add_obstacle(const Obstacle& obstacle) {
  Impl& m = *impl_;
  const int handle = m.next_obstacle_handle;
  m.add_obstacle_body(obstacle, handle, "added obstacle " + std::to_string(handle));
  return handle;
}

void Simulation::move_obstacle(int handle, const Obstacle& obstacle) {
  Impl& m = *impl_;
  const auto [body, twin] = m.obstacle_body(handle, "move_obstacle");
  const btTransform X = Impl::obstacle_pose(obstacle);
  const btVector3 o = X.getOrigin();
  if (!(std::isfinite(o.x()) && std::isfinite(o.y()) && std::isfinite(o.z()) && std::isfinite(X.getRotation().w())))
    throw std::invalid_argument("Simulation::move_obstacle: non-finite pose for handle " + std::to_string(handle));
  body->setWorldTransform(X);
  if (body->getMotionState() != nullptr) body->getMotionState()->setWorldTransform(X);
  m.world->updateSingleAabb(body);
  twin->setWorldTransform(X);
  m.ray_world->updateSingleAabb(twin);
  if (const auto it = m.ray_twin2.find(twin); it != m.ray_twin2.end()) {
    it->second->setWorldTransform(X);
    m.ray_world2->updateSingleAabb(it->second.get());
  }
  btVector3 lo, hi;
  twin->getCollisionShape()->getAabb(X, lo, hi);
  m.ray_z_max = std::max(m.ray_z_max, static_cast<double>(hi.z()));
}

void Simulation::remove_obstacle(int handle) {
  Impl& m = *impl_;
  const auto [body, twin] = m.obstacle_body(handle, "remove_obstacle");
  m.world->removeRigidBody(body);
  m.ray_world->removeCollisionObject(twin);
  if (const auto it = m.ray_twin2.find(twin); it != m.ray_twin2.end()) {
    m.ray_world2->removeCollisionObject(it->second.get());
    m.ray_twin2.erase(it);
  }
  std::erase_if(m.statics, [b = body](const std::unique_ptr<btRigidBody>& p) { return p.get() == b; });
  std::erase_if(m.ray_objects, [o = twin](const std::unique_ptr<btCollisionObject>& p) { return p.get() == o; });
  m.obstacle_bodies.erase(handle);
}

std::vector<int> Simulation::obstacle_handles() const {
  std::vector<int> out;
  for (const auto& [h, bodies] : impl_->obstacle_bodies) out.push_back(h);
  return out;
}

std::optional<LidarScan> Simulation::lidar_scan() {
  std::optional<LidarScan> out = std::move(impl_->pending_scan);
  impl_->pending_scan.reset();
  return out;
}

LidarScan Simulation::scan_now() const { return impl_->scan(); }

double Simulation::cast_ray(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const {
  return impl_->ray(*impl_->ray_world, bt(from_W), bt(to_W));
}

const RobotModel& Simulation::model() const { return impl_->model; }
const LegGeometry& Simulation::legs() const { return impl_->legs; }
const SimParams& Simulation::params() const { return impl_->params; }

std::vector<Eigen::Isometry3d> Simulation::link_transforms() const {
  const Impl& s = *impl_;
  std::vector<double> q(s.model.joints.size(), 0.0);
  for (int i = 0; i < kJoints; ++i) q[static_cast<std::size_t>(s.legs.joint_index[i])] = s.state.q[i];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = s.state.q_WB.toRotationMatrix();
  X.translation() = s.state.p_WB;
  return link_world_transforms(s.model, X, q);
}

}  // namespace ptnav::physics
