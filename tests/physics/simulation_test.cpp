// Tests physics/simulation.hpp: the Bullet A1 stands, trots on commands, climbs a 15 deg ramp,
// crosses a plank, survives a kick, is deterministic; LiDAR, disturbances, contacts, bad input.
#include "physics/simulation.hpp"

#include "app/config/asset_paths.hpp"

#include <cmath>
#include <cstring>
#include <functional>

#include <gtest/gtest.h>

#include "app/config/scenario_io.hpp"
#include "physics/input_error.hpp"
#include "physics/walk_metrics.hpp"

namespace ptnav::physics {
namespace {

constexpr double kDeg = M_PI / 180.0;

SimPaths paths_for(const std::string& scenario_file = "") {
  SimPaths p;
  p.urdf_file = "assets/a1/a1.urdf";
  p.resolve_mesh = ptnav::app::scenario_file_resolver(scenario_file);
  p.scenario_file = scenario_file;
  return p;
}

Scenario flat() {
  Scenario s;
  s.name = "flat";
  s.bounds.min = Eigen::Vector2d(-50, -50);
  s.bounds.max = Eigen::Vector2d(50, 50);
  return s;
}

SimParams no_lidar() {
  SimParams p;
  p.lidar.enabled = false;
  return p;
}

// Runs for `duration` seconds, calling `policy` (may set commands) every 10 ms; metrics over the last 80 %.
WalkMetrics run(Simulation* sim, const Scenario& scenario, double duration,
                const std::function<void(Simulation*)>& policy = {}) {
  WalkRecorder rec(sim->time() + 0.2 * duration);
  const double h = sim->params().physics.step_s;
  const long steps = std::lround(duration / h);
  for (long i = 0; i < steps; ++i) {
    if (policy && i % 10 == 0) policy(sim);
    sim->step(h);
    const RobotState& s = sim->state();
    rec.add(s, terrain_height(scenario, s.p_WB.x(), s.p_WB.y()));
  }
  return rec.metrics();
}

TEST(Simulation, StandsStillSixtySecondsAtNominalHeightAndUpright) {
  const Scenario s = flat();
  Simulation sim(s, no_lidar(), 1, paths_for());
  const double nominal = sim.params().gait.body_height;
  double worst = 0.0, tilt = 0.0;
  const long steps = std::lround(60.0 / sim.params().physics.step_s);
  for (long i = 0; i < steps; ++i) {
    sim.step(sim.params().physics.step_s);
    const RobotState& st = sim.state();
    worst = std::max(worst, std::abs(st.p_WB.z() - nominal));
    tilt = std::max({tilt, std::abs(st.roll), std::abs(st.pitch)});
  }
  EXPECT_LT(worst, 0.02) << "trunk height left nominal by " << worst << " m";
  EXPECT_LT(tilt, 2.0 * kDeg) << "tilt " << tilt / kDeg << " deg";
  EXPECT_FALSE(sim.state().fallen);
  EXPECT_LT(sim.state().p_WB.head<2>().norm(), 0.05) << "drifted while standing";
  EXPECT_FALSE(sim.state().trotting);
}

TEST(Simulation, StandsUpFromACrouchThenWalks) {
  const Scenario s = flat();
  SimParams p = no_lidar();
  p.start_crouched = true;
  Simulation sim(s, p, 1, paths_for());
  EXPECT_LT(sim.state().p_WB.z(), 0.15);
  EXPECT_TRUE(sim.state().standing_up);
  sim.set_command(0.5, 0.0, 0.0);
  run(&sim, s, 1.0);
  EXPECT_LT(sim.state().p_WB.head<2>().norm(), 0.05) << "commands wait until the robot stands";
  run(&sim, s, 1.0);
  EXPECT_FALSE(sim.state().standing_up);
  EXPECT_NEAR(sim.state().p_WB.z(), p.gait.body_height, 0.02);
  const WalkMetrics m = run(&sim, s, 3.0);
  EXPECT_NEAR(m.mean_velocity.x(), 0.5, 0.05);
  EXPECT_FALSE(m.fallen);
}

struct TrackCase {
  double vx, vy, wz;
};

class Tracking : public ::testing::TestWithParam<TrackCase> {};

// Mean error within 10 % of the command or 0.05 m/s (0.05 rad/s), whichever is larger; tilt < 10 deg.
TEST_P(Tracking, MeanVelocityWithinTolerance) {
  const TrackCase c = GetParam();
  const Scenario s = flat();
  Simulation sim(s, no_lidar(), 1, paths_for());
  sim.set_command(c.vx, c.vy, c.wz);
  const WalkMetrics m = run(&sim, s, 6.0);
  const Eigen::Vector3d cmd(c.vx, c.vy, c.wz);
  for (int i = 0; i < 3; ++i) {
    const double tol = std::max(0.1 * std::abs(cmd[i]), 0.05);
    EXPECT_NEAR(m.mean_velocity[i], cmd[i], tol) << "component " << i;
  }
  std::printf("[ tracking ] cmd (%.2f, %.2f, %.2f) -> mean (%.3f, %.3f, %.3f), max roll %.1f deg, pitch %.1f deg\n", c.vx,
              c.vy, c.wz, m.mean_velocity.x(), m.mean_velocity.y(), m.mean_velocity.z(), m.max_roll / kDeg, m.max_pitch / kDeg);
  EXPECT_LT(m.max_roll, 10.0 * kDeg);
  EXPECT_LT(m.max_pitch, 10.0 * kDeg);
  EXPECT_FALSE(m.fallen);
}

INSTANTIATE_TEST_SUITE_P(Commands, Tracking,
                         ::testing::Values(TrackCase{0.5, 0.0, 0.0}, TrackCase{1.0, 0.0, 0.0}, TrackCase{0.0, 0.3, 0.0},
                                           TrackCase{0.0, 0.0, 0.8}, TrackCase{0.5, 0.2, 0.5}, TrackCase{-0.4, 0.0, 0.0}));

TEST(Simulation, ClimbsAndDescendsAFifteenDegreeRamp) {
  const std::string file = "tests/physics/testdata/ramp15.yaml";
  const Scenario s = app::load_scenario(file);
  Simulation sim(s, no_lidar(), 1, paths_for(file));
  sim.set_command(0.4, 0.0, 0.0);
  double top = 0.0;
  const WalkMetrics m = run(&sim, s, 14.0, [&](Simulation* x) { top = std::max(top, x->state().p_WB.z()); });
  EXPECT_FALSE(m.fallen);
  EXPECT_GT(top, 0.4 + 0.25) << "never reached the platform";
  EXPECT_GT(sim.state().p_WB.x(), 4.3) << "did not get down the far ramp";
  EXPECT_LT(sim.state().p_WB.z(), 0.4) << "not back on the ground";
}

TEST(Simulation, CrossesTheRaisedPlankWithHeadingAndLateralCorrection) {
  const std::string file = "tests/physics/testdata/plank.yaml";
  const Scenario s = app::load_scenario(file);
  Simulation sim(s, no_lidar(), 1, paths_for(file));
  double top = 0.0;
  // Simple correction: steer back to the centre line y = 0 with heading 0.
  const WalkMetrics m = run(&sim, s, 22.0, [&](Simulation* x) {
    const RobotState& st = x->state();
    top = std::max(top, st.p_WB.z());
    const double vy_world = -1.5 * st.p_WB.y();
    x->set_command(0.4, std::clamp(vy_world * std::cos(st.yaw), -0.2, 0.2), std::clamp(-2.0 * st.yaw, -0.5, 0.5));
  });
  EXPECT_FALSE(m.fallen);
  EXPECT_GT(top, 0.3 + 0.25) << "never walked on the plank";
  EXPECT_GT(sim.state().p_WB.x(), 3.6) << "did not reach the far end";
  EXPECT_LT(sim.state().p_WB.z(), 0.4);
}

TEST(Simulation, SurvivesALateralKickWhileTrotting) {
  const std::string file = "tests/physics/testdata/kick.yaml";
  const Scenario s = app::load_scenario(file);
  Simulation sim(s, no_lidar(), 1, paths_for(file));
  sim.set_command(0.5, 0.0, 0.0);
  const WalkMetrics before = run(&sim, s, 2.99);
  const Eigen::Vector3d v0 = sim.state().v_WB;
  sim.step(0.02);
  EXPECT_GT(sim.state().v_WB.y() - v0.y(), 0.4) << "the kick did not push the trunk sideways";
  const WalkMetrics after = run(&sim, s, 4.0);
  EXPECT_FALSE(before.fallen);
  EXPECT_FALSE(after.fallen);
  EXPECT_NEAR(after.mean_velocity.x(), 0.5, 0.1) << "did not resume walking";
}

TEST(Simulation, DragPushesTheTrunk) {
  Scenario s = flat();
  s.disturbances.push_back(Drag{1.0, 2.0, Eigen::Vector3d(0.0, -25.0, 0.0)});
  Simulation sim(s, no_lidar(), 1, paths_for());
  run(&sim, s, 2.5);
  EXPECT_FALSE(sim.state().fallen);
  EXPECT_LT(sim.state().p_WB.y(), -0.05) << "a 25 N drag for 1 s should move a standing A1";
}

TEST(Simulation, SameSeedGivesBitIdenticalTrajectories) {
  Scenario s = flat();
  s.disturbances.push_back(Kick{1.0, Eigen::Vector3d(3.0, 4.0, 0.0)});
  SimParams p;
  p.noise.enabled = true;
  p.noise.position_stddev = 0.01;
  p.noise.drift_stddev = 0.01;
  auto trajectory = [&](std::uint64_t seed) {
    Simulation sim(s, p, seed, paths_for());
    sim.set_command(0.6, 0.1, 0.3);
    std::vector<double> out;
    for (int i = 0; i < 2500; ++i) {
      sim.step(0.001);
      const RobotState& st = sim.state();
      out.insert(out.end(), {st.p_WB.x(), st.p_WB.y(), st.p_WB.z(), st.q_WB.w(), st.q_WB.x(), st.v_WB.x(), st.estimate.position.x()});
      out.insert(out.end(), st.q.begin(), st.q.end());
      if (auto scan = sim.lidar_scan()) out.insert(out.end(), scan->ranges.begin(), scan->ranges.end());
    }
    return out;
  };
  const std::vector<double> a = trajectory(7), b = trajectory(7), c = trajectory(8);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << "same seed, different trajectory";
  EXPECT_NE(a, c) << "the seed should change the noisy estimate";
}

// Analytic distance along a ray to an axis-aligned box (slab method); +inf if missed.
double ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = 1e9;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < lo[i] || o[i] > hi[i]) return INFINITY;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 ? t0 : INFINITY;
}

TEST(Simulation, LidarRangesMatchTheAnalyticRayBoxDistance) {
  Scenario s = flat();
  BoxObstacle box;
  box.center = Eigen::Vector3d(3.0, 0.5, 0.6);
  box.size = Eigen::Vector3d(1.0, 2.0, 1.2);
  s.obstacles.push_back(box);
  Simulation sim(s, SimParams{}, 1, paths_for());
  const LidarScan scan = sim.scan_now();
  const LidarParams& lp = sim.params().lidar;
  ASSERT_EQ(scan.ranges.size(), static_cast<std::size_t>(lp.beams * lp.samples_per_rev));
  const Eigen::Matrix3d R = scan.R_WS.toRotationMatrix();
  int compared = 0;
  double worst = 0.0;
  for (int b = 0; b < lp.beams; ++b) {
    const double el = (lp.fov_down_deg + (lp.fov_up_deg - lp.fov_down_deg) * b / (lp.beams - 1)) * kDeg;
    for (int k = 0; k < lp.samples_per_rev; ++k) {
      const double az = 2.0 * M_PI * k / lp.samples_per_rev;
      const Eigen::Vector3d d = R * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      const double t_box = ray_box(scan.origin_W, d, box.center - 0.5 * box.size, box.center + 0.5 * box.size);
      const double t_ground = d.z() < 0.0 ? -scan.origin_W.z() / d.z() : INFINITY;
      const double expect = std::min(t_box, t_ground);
      const float got = scan.ranges[static_cast<std::size_t>(b * lp.samples_per_rev + k)];
      if (!(t_box < t_ground) || t_box > lp.range_max) continue;  // compare the rays that meet the box
      ASSERT_TRUE(std::isfinite(got)) << "beam " << b << " azimuth " << k << " missed the box";
      worst = std::max(worst, std::abs(got - expect));
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  std::printf("[ lidar ] %d rays on the box, worst range error %.3g m\n", compared, worst);
  EXPECT_LT(worst, 1e-3) << "worst LiDAR range error " << worst << " m over " << compared << " rays";
  EXPECT_EQ(scan.points_W.size(), static_cast<std::size_t>(std::count_if(scan.ranges.begin(), scan.ranges.end(),
                                                                      [](float r) { return std::isfinite(r); })));
}

TEST(Simulation, LidarScansArriveAtTheConfiguredRate) {
  const Scenario s = flat();
  Simulation sim(s, SimParams{}, 1, paths_for());
  int scans = 0;
  double last_stamp = -1.0;
  for (int i = 0; i < 1000; ++i) {
    sim.step(0.001);
    if (auto scan = sim.lidar_scan()) {
      ++scans;
      EXPECT_EQ(scan->sequence, scans) << "revolutions are numbered from 1 on the schedule";
      EXPECT_GT(scan->stamp, last_stamp);
      EXPECT_LE(scan->stamp, sim.time() + 1e-12) << "taken in this step";
      EXPECT_GT(scan->stamp, sim.time() - 0.001 - 1e-12) << "taken in this step";
      last_stamp = scan->stamp;
    }
  }
  EXPECT_EQ(scans, 10);
  EXPECT_EQ(sim.scan_now().sequence, 0) << "a scan off the schedule has no number";
}

TEST(Simulation, NanCommandIsRejectedAndCountedAndNeverApplied) {
  const Scenario s = flat();
  Simulation sim(s, no_lidar(), 1, paths_for());
  EXPECT_EQ(sim.set_command(0.3, 0.0, 0.0), CommandStatus::kAccepted);
  EXPECT_EQ(sim.set_command(NAN, 0.0, 0.0), CommandStatus::kRejected);
  EXPECT_EQ(sim.set_command(0.0, INFINITY, 0.0), CommandStatus::kRejected);
  EXPECT_EQ(sim.state().commands_rejected, 2);
  EXPECT_EQ(sim.state().command, Eigen::Vector3d(0.3, 0.0, 0.0));
  run(&sim, s, 2.0);
  EXPECT_TRUE(sim.state().p_WB.allFinite());
  EXPECT_GT(sim.state().p_WB.x(), 0.3) << "the last valid command should still be walked";
}

TEST(Simulation, OutOfLimitCommandsAreClampedAndCounted) {
  const Scenario s = flat();
  Simulation sim(s, no_lidar(), 1, paths_for());
  const CommandLimits& l = sim.params().limits;
  EXPECT_EQ(sim.set_command(5.0, -3.0, 9.0), CommandStatus::kClamped);
  EXPECT_EQ(sim.state().command, Eigen::Vector3d(l.vx_max, -l.vy_max, l.wz_max));
  EXPECT_EQ(sim.state().commands_clamped, 1);
}

TEST(Simulation, CountsCollisionsWithObstacles) {
  Scenario s = flat();
  BoxObstacle wall;
  wall.center = Eigen::Vector3d(1.5, 0.0, 0.5);
  wall.size = Eigen::Vector3d(0.2, 3.0, 1.0);
  s.obstacles.push_back(wall);
  Simulation sim(s, no_lidar(), 1, paths_for());
  sim.set_command(0.5, 0.0, 0.0);
  run(&sim, s, 4.0);
  EXPECT_GT(sim.state().collisions, 0);
  EXPECT_LT(sim.state().p_WB.x(), 1.4) << "walked through the wall";
}

TEST(Simulation, LoadsMeshObstaclesFromObjStlAndGltf) {
  const std::string file = "tests/physics/testdata/meshes.yaml";
  const Scenario s = app::load_scenario(file);
  Simulation sim(s, no_lidar(), 1, paths_for(file));
  const double z = 0.3;
  // Each cube (0.6 m) stands with its near face 0.3 m before its centre.
  EXPECT_NEAR(sim.cast_ray({0.0, 0.0, z}, {5.0, 0.0, z}), 1.7, 1e-3);
  EXPECT_NEAR(sim.cast_ray({0.0, 0.0, z}, {0.0, 5.0, z}), 1.7, 1e-3);
  EXPECT_NEAR(sim.cast_ray({0.0, 0.0, z}, {-5.0, 0.0, z}), 1.7, 1e-3);
}

TEST(Simulation, MissingMeshFileNamesScenarioFileAndField) {
  const std::string file = "tests/physics/testdata/missing_mesh.yaml";
  const Scenario s = app::load_scenario(file);
  try {
    Simulation sim(s, no_lidar(), 1, paths_for(file));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.field(), "obstacles[1].mesh.file");
    EXPECT_NE(std::string(e.what()).find("no_such_mesh.obj"), std::string::npos) << e.what();
  }
}

TEST(Simulation, RoughTerrainFollowsTerrainHeight) {
  Scenario s = flat();
  Rough r;
  r.min = Eigen::Vector2d(-2.0, -2.0);
  r.max = Eigen::Vector2d(2.0, 2.0);
  r.amplitude = 0.03;
  s.terrain.push_back(r);
  Simulation sim(s, no_lidar(), 1, paths_for());
  double worst = 0.0;
  for (double x = -2.5; x <= 2.5; x += 0.37) {
    for (double y = -2.5; y <= 2.5; y += 0.41) {
      const double d = sim.cast_ray({x, y, 1.0}, {x, y, -1.0});
      worst = std::max(worst, std::abs((1.0 - d) - terrain_height(s, x, y)));
    }
  }
  EXPECT_LT(worst, 0.005) << "heightfield departs from terrain_height by " << worst << " m";
  sim.set_command(0.4, 0.0, 0.0);
  run(&sim, s, 5.0);
  EXPECT_FALSE(sim.state().fallen);
}

TEST(Simulation, ExposesTheModelForTheViewer) {
  const Scenario s = flat();
  Simulation sim(s, no_lidar(), 1, paths_for());
  const RobotModel& m = sim.model();
  const std::vector<Eigen::Isometry3d> X = sim.link_transforms();
  ASSERT_EQ(X.size(), m.links.size());
  for (int leg = 0; leg < kLegs; ++leg) {
    const Eigen::Vector3d foot = X[static_cast<std::size_t>(sim.legs().foot_link[leg])].translation();
    EXPECT_LT((foot - sim.state().foot_W[leg]).norm(), 1e-9);
    EXPECT_NEAR(foot.z(), sim.legs().foot_radius, 0.01) << "standing feet rest on the ground";
  }
  int with_mesh = 0;
  for (const RobotLink& l : m.links) {
    for (const Shape& v : l.visuals) with_mesh += (v.kind == Shape::Kind::kMesh && !v.mesh.indices.empty()) ? 1 : 0;
  }
  EXPECT_EQ(with_mesh, 17);
}

}  // namespace
}  // namespace ptnav::physics
