// Tests core/planning/trajectory_optimizer.hpp: the gradient of the full cost (13) against
// finite differences, optimisation on small analytic disc maps (collision-free, within limits,
// faster than the guess), the terrain detour, the post-check restarts and honest failure,
// degenerate and invalid inputs, and make_optimizer_input.
#include "core/planning/trajectory_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/mapping/grid_planning_map.hpp"
#include "tests/core/planning/disc_map.hpp"

namespace ptnav {
namespace {

// %g text of a number for RecordProperty.
std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

using testing::Bump;
using testing::Disc;
using testing::DiscMap;
using testing::grid_path;
using testing::polyline;

// Input from a polyline guess, starting and stopping at rest.
OptimizerInput rest_to_rest(const Trajectory& guess, double piece_length = 0.75) {
  OptimizerInput in = make_optimizer_input(guess, piece_length);
  in.head.rightCols<2>().setZero();
  in.tail.rightCols<2>().setZero();
  return in;
}

DiscMap two_disc_map() {
  DiscMap map;
  map.discs = {{{3.0, 0.3}, 0.8}, {{7.0, -0.4}, 0.8}};
  return map;
}

// Central-difference check of TrajectoryCost::evaluate in q and T; returns the worst relative error.
double gradient_error(TrajectoryCost* cost, const Eigen::Matrix2Xd& q, const Eigen::VectorXd& t, CostBreakdown* b) {
  Eigen::Matrix2Xd gq;
  Eigen::VectorXd gt;
  (void)cost->evaluate(q, t, &gq, &gt, b);
  Eigen::Matrix2Xd fq(2, q.cols());
  Eigen::VectorXd ft(t.size());
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    for (int a = 0; a < 2; ++a) {
      const double h = 1e-6;
      Eigen::Matrix2Xd qp = q, qm = q;
      qp(a, i) += h;
      qm(a, i) -= h;
      fq(a, i) = (cost->evaluate(qp, t, nullptr, nullptr) - cost->evaluate(qm, t, nullptr, nullptr)) / (2 * h);
    }
  }
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const double h = 1e-6 * t(i);
    Eigen::VectorXd tp = t, tm = t;
    tp(i) += h;
    tm(i) -= h;
    ft(i) = (cost->evaluate(q, tp, nullptr, nullptr) - cost->evaluate(q, tm, nullptr, nullptr)) / (2 * h);
  }
  const double eq = q.cols() > 0 ? (fq - gq).norm() / gq.norm() : 0.0;
  return std::max(eq, (ft - gt).norm() / gt.norm());
}

TEST(TrajectoryCost, FullCostGradientMatchesFiniteDifferences) {
  DiscMap map = two_disc_map();
  map.bumps = {{{5.0, 1.0}, 1.0, 0.8}, {{1.5, -1.0}, 0.7, 0.5}};
  map.lo = {-5.0, -0.2};  // the lower bound is within a cell of the noisy waypoints: its penalty is active
  std::mt19937 rng(21);
  std::normal_distribution<double> nd(0.0, 0.15);
  double worst = 0.0;
  for (bool per_axis : {true, false}) {
    TrajectoryOptimizerParams p;
    p.per_axis_limits = per_axis;
    p.max_vel = 0.6;  // low limits, so J_d is active
    p.max_acc = 0.5;
    p.max_jerk = 1.0;
    for (int trial = 0; trial < 4; ++trial) {
      // A guess that cuts through both discs (J_o in both the cubic and the continuation).
      OptimizerInput in = rest_to_rest(polyline({{0, 0}, {10, 0}}, 0.8), 1.0);
      in.head.col(1) << 0.3, 0.1;
      for (Eigen::Index i = 0; i < in.waypoints.cols(); ++i) in.waypoints.col(i) += Eigen::Vector2d(nd(rng), nd(rng));
      for (Eigen::Index i = 0; i < in.durations.size(); ++i) in.durations(i) *= 1.0 + nd(rng);
      TrajectoryCost cost(p, map, in);
      CostBreakdown b;
      worst = std::max(worst, gradient_error(&cost, in.waypoints, in.durations, &b));
      EXPECT_GT(b.obstacle, 0.0);
      EXPECT_GT(b.dynamics, 0.0);
      EXPECT_GT(b.terrain, 0.0);
      EXPECT_GT(b.energy, 0.0);
    }
  }
  RecordProperty("worst_relative_error", fmt_g(worst));
  EXPECT_LT(worst, 1e-6);
}

TEST(TrajectoryCost, SolverVariablesChainThroughTheTimeMap) {
  const DiscMap map = two_disc_map();
  const OptimizerInput in = rest_to_rest(polyline({{0, 0}, {3, -1.5}, {10, 0}}, 0.8));
  TrajectoryCost cost(TrajectoryOptimizerParams{}, map, in);
  const Eigen::VectorXd x = cost.pack(in.waypoints, in.durations);
  Eigen::VectorXd g(x.size()), dummy(x.size());
  (void)cost.evaluate_x(x, &g);
  Eigen::VectorXd fd(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp(i) += 1e-6;
    xm(i) -= 1e-6;
    fd(i) = (cost.evaluate_x(xp, &dummy) - cost.evaluate_x(xm, &dummy)) / 2e-6;
  }
  EXPECT_LT((fd - g).norm() / g.norm(), 1e-6);
}

// Issue 17, paper-literal J_o / J_d (waypoint_penalties): evaluated only at the waypoints, so a
// disc between two waypoints costs nothing there while the sampled integral sees it; the gradient
// of the literal form is still exact.
TEST(TrajectoryCost, WaypointPenaltiesSeeOnlyTheWaypoints) {
  DiscMap map;
  map.discs = {{{2.5, 0.0}, 0.3}};  // on the straight guess, between the waypoints at x = 2 and 3
  const OptimizerInput in = rest_to_rest(polyline({{0, 0}, {5, 0}}, 0.5), 1.0);
  ASSERT_EQ(in.waypoints.cols(), 4);
  TrajectoryOptimizerParams sampled, literal;
  literal.waypoint_penalties = true;
  CostBreakdown bs, bl;
  TrajectoryCost cs(sampled, map, in), cl(literal, map, in);
  (void)cs.evaluate(in.waypoints, in.durations, nullptr, nullptr, &bs);
  (void)cl.evaluate(in.waypoints, in.durations, nullptr, nullptr, &bl);
  EXPECT_GT(bs.obstacle, 0.0);
  // d_c = inflation + 0.2; the waypoints at x = 2, 3 are 0.2 m from the disc's surface.
  const double dc = map.inflation_radius() + literal.clearance_margin, x = dc - 0.2;
  EXPECT_NEAR(bl.obstacle, x > 0.0 ? 2.0 * x * x * x : 0.0, 1e-9);
  // Gradient of the literal form (noisy waypoints, low limits so J_d is active).
  literal.max_vel = 0.3;
  literal.max_acc = 0.2;
  literal.max_jerk = 0.5;
  std::mt19937 rng(5);
  std::normal_distribution<double> nd(0.0, 0.1);
  OptimizerInput noisy = in;
  for (Eigen::Index i = 0; i < noisy.waypoints.cols(); ++i) noisy.waypoints.col(i) += Eigen::Vector2d(nd(rng), nd(rng));
  TrajectoryCost cn(literal, map, noisy);
  CostBreakdown b;
  EXPECT_LT(gradient_error(&cn, noisy.waypoints, noisy.durations, &b), 1e-6);
  EXPECT_GT(b.dynamics, 0.0);
}

// A map whose distance field reads 0.1 m more than its nearest-obstacle pairs (a stand-in for the
// grid's interpolated field): sv_pairs must use the pairs.
class OffsetFieldMap final : public PlanningMap {
 public:
  explicit OffsetFieldMap(const DiscMap& m) : m_(m) {}
  Eigen::Vector2d min_corner() const override { return m_.min_corner(); }
  Eigen::Vector2d max_corner() const override { return m_.max_corner(); }
  double resolution() const override { return m_.resolution(); }
  double inflation_radius() const override { return m_.inflation_radius(); }
  bool in_collision(const Eigen::Vector2d& p) const override { return m_.in_collision(p); }
  double clearance(const Eigen::Vector2d& p) const override { return m_.clearance(p); }
  bool nearest_obstacle(const Eigen::Vector2d& p, double r, ObstaclePair* pair) const override {
    return m_.nearest_obstacle(p, r, pair);
  }
  bool obstacle_distance(const Eigen::Vector2d& p, double r, double* d, Eigen::Vector2d* g) const override {
    if (!PlanningMap::obstacle_distance(p, r, d, g)) return false;
    *d += 0.1;
    return true;
  }
  double terrain_cost(const Eigen::Vector2d& p, Eigen::Vector2d* g) const override { return m_.terrain_cost(p, g); }
  double obstacle_density(const Eigen::Vector2d& p, double d_s) const override { return m_.obstacle_density(p, d_s); }

 private:
  const DiscMap& m_;
};

TEST(TrajectoryCost, SvPairsUseTheNearestObstaclePairNotTheField) {
  const DiscMap discs = two_disc_map();
  const OffsetFieldMap map(discs);
  const OptimizerInput in = rest_to_rest(polyline({{0, 0}, {10, 0}}, 0.8), 1.0);
  TrajectoryOptimizerParams field, pairs;
  pairs.sv_pairs = true;
  CostBreakdown bf, bp, bd;
  TrajectoryCost cf(field, map, in), cp(pairs, map, in), cd(field, discs, in);
  (void)cf.evaluate(in.waypoints, in.durations, nullptr, nullptr, &bf);
  (void)cp.evaluate(in.waypoints, in.durations, nullptr, nullptr, &bp);
  (void)cd.evaluate(in.waypoints, in.durations, nullptr, nullptr, &bd);
  EXPECT_LT(bf.obstacle, bp.obstacle);            // the field reads farther from the discs
  EXPECT_NEAR(bp.obstacle, bd.obstacle, 1e-12);   // the pairs are the disc map's own
}

TEST(OptimizeTrajectory, AvoidsDiscsWithinLimitsAndIsFasterThanTheGuess) {
  const DiscMap map = two_disc_map();
  const Trajectory guess = polyline({{0, 0}, {3, -1.2}, {7, 1.0}, {10, 0}}, 0.5);
  ASSERT_EQ(check_trajectory(TrajectoryOptimizerParams{}, map, guess, 0.01).collisions, 0);
  const TrajectoryOptimizerParams p;
  const OptimizeResult r = optimize_trajectory(p, map, rest_to_rest(guess));
  ASSERT_EQ(r.status, OptimizeStatus::kSuccess) << r.detail;
  const TrajectoryCheck c = check_trajectory(p, map, r.trajectory, 0.01);
  EXPECT_EQ(c.collisions, 0);
  EXPECT_LE(c.max_vel, 1.05 * p.max_vel);
  EXPECT_LE(c.max_acc, 1.05 * p.max_acc);
  EXPECT_LE(c.max_jerk, 1.05 * p.max_jerk);
  EXPECT_LT(r.trajectory.duration(), 0.8 * guess.duration()) << r.detail;
  EXPECT_LT(r.cost.total, r.initial_cost.total);
  // Ends where asked, at rest.
  EXPECT_LT((r.trajectory.position(r.trajectory.duration()) - Eigen::Vector2d(10, 0)).norm(), 1e-6);
  EXPECT_LT(r.trajectory.velocity(r.trajectory.duration()).norm(), 1e-6);
  EXPECT_LE(r.iterations, 4 * p.max_iterations);
}

TEST(OptimizeTrajectory, RandomDiscMapsGiveCollisionFreeTrajectoriesWithinLimits) {
  std::mt19937 rng(1000);
  std::uniform_real_distribution<double> ux(2.0, 10.0), uy(-3.0, 3.0), ur(0.3, 0.8);
  TrajectoryOptimizerParams p;
  int solved = 0, tried = 0;
  for (int seed = 0; seed < 12; ++seed) {
    DiscMap map;
    map.lo = {-2.0, -5.0};
    map.hi = {14.0, 5.0};
    for (int k = 0; k < 7; ++k) map.discs.push_back({{ux(rng), uy(rng)}, ur(rng)});
    const Eigen::Vector2d start(0.0, 0.0), goal(12.0, 0.0);
    const std::vector<Eigen::Vector2d> path = grid_path(map, start, goal);
    if (path.empty() || map.in_collision(start) || map.in_collision(goal)) continue;
    ++tried;
    const Trajectory guess = polyline(path, 0.5);
    const OptimizeResult r = optimize_trajectory(p, map, rest_to_rest(guess));
    const TrajectoryCheck c = check_trajectory(p, map, r.trajectory, 0.01);
    EXPECT_EQ(r.status, OptimizeStatus::kSuccess) << "map " << seed << ": " << r.detail;
    if (r.status != OptimizeStatus::kSuccess) continue;
    ++solved;
    EXPECT_EQ(c.collisions, 0) << "map " << seed;
    EXPECT_LE(c.max_vel, 1.05 * p.max_vel) << "map " << seed;
    EXPECT_LE(c.max_acc, 1.05 * p.max_acc) << "map " << seed;
    EXPECT_LE(c.max_jerk, 1.05 * p.max_jerk) << "map " << seed;
    EXPECT_LT(r.trajectory.duration(), guess.duration()) << "map " << seed;
  }
  EXPECT_GE(tried, 8);
  EXPECT_EQ(solved, tried);
}

TEST(OptimizeTrajectory, TerrainTermDetoursAroundAHighCostPatch) {
  DiscMap map;
  map.bumps = {{{5.0, 0.2}, 0.5, 0.9}};  // a costly patch just left of the straight line
  const OptimizerInput in = rest_to_rest(polyline({{0, 0}, {10, 0}}, 0.5));
  TrajectoryOptimizerParams flat;
  flat.weight_terrain = 0.0;
  TrajectoryOptimizerParams aware;  // default weight_terrain
  const OptimizeResult a = optimize_trajectory(flat, map, in);
  const OptimizeResult b = optimize_trajectory(aware, map, in);
  ASSERT_EQ(a.status, OptimizeStatus::kSuccess) << a.detail;
  ASSERT_EQ(b.status, OptimizeStatus::kSuccess) << b.detail;
  // Terrain integral of each result, measured the same way (line integral sampled at 0.01 s).
  const auto terrain = [&](const Trajectory& t) {
    double sum = 0.0;
    for (double s = 0.0; s < t.duration(); s += 0.01) sum += map.terrain_cost(t.position(s), nullptr) * t.velocity(s).norm() * 0.01;
    return sum;
  };
  const double ja = terrain(a.trajectory), jb = terrain(b.trajectory);
  RecordProperty("terrain_integral_unaware", fmt_g(ja));
  RecordProperty("terrain_integral_aware", fmt_g(jb));
  EXPECT_LT(jb, 0.5 * ja);
  // The aware path passes the patch on the far side (y < 0 at x = 5), the unaware one stays on the line.
  const auto y_at_x5 = [](const Trajectory& t) {
    for (double s = 0.0; s < t.duration(); s += 0.005)
      if (t.position(s).x() >= 5.0) return t.position(s).y();
    return 0.0;
  };
  EXPECT_LT(y_at_x5(b.trajectory), -0.4);
  EXPECT_NEAR(y_at_x5(a.trajectory), 0.0, 0.05);
  // The detour costs little time.
  EXPECT_LT(b.trajectory.duration(), 1.3 * a.trajectory.duration());
}

TEST(OptimizeTrajectory, RestartsRaiseTheCollisionWeightAndFailuresAreReported) {
  DiscMap map;
  map.discs = {{{5.0, 0.0}, 1.0}};
  // Hugging the disc; with norm limits (the default) straightening pays, so a weak J_o lets the
  // path cut in.
  const OptimizerInput in = rest_to_rest(polyline({{0, 0}, {5, -1.6}, {10, 0}}, 0.5));
  // A collision weight far too small even after 3 doublings: the result cuts through and says so.
  TrajectoryOptimizerParams weak;
  weak.per_axis_limits = false;
  weak.weight_obstacle = 1e-3;
  const OptimizeResult r = optimize_trajectory(weak, map, in);
  EXPECT_EQ(r.status, OptimizeStatus::kCollision);
  EXPECT_EQ(r.restarts, 3);
  EXPECT_GT(r.check.collisions, 0);
  EXPECT_NE(r.detail.find("collision"), std::string::npos);
  // A weight that is short by less than the restarts can make up is rescued by them.
  TrajectoryOptimizerParams low;
  low.per_axis_limits = false;
  low.weight_obstacle = 30.0;
  const OptimizeResult s = optimize_trajectory(low, map, in);
  EXPECT_EQ(s.status, OptimizeStatus::kSuccess) << s.detail;
  EXPECT_EQ(s.check.collisions, 0);
  EXPECT_GE(s.restarts, 1);
  RecordProperty("restarts_needed_at_30", fmt_g(s.restarts));
}

TEST(OptimizeTrajectory, StaysInsideTheMapBoundsInANarrowPassageAtTheEdge) {
  // The only way past the disc is a 0.3 m strip between its inflated edge (y = -0.5) and the
  // map's lower bound (y = -0.8); J_o (d_c = 0.5 m) pushes the path toward the bound, which
  // must hold it.
  DiscMap map;
  map.lo = {-1.0, -0.8};
  map.hi = {11.0, 5.0};
  map.discs = {{{5.0, 0.8}, 1.0}, {{5.0, 3.0}, 1.0}};  // the top passage is closed too
  const Trajectory guess = polyline({{0, 0}, {4.0, -0.65}, {6.0, -0.65}, {10, 0}}, 0.5);
  ASSERT_EQ(check_trajectory(TrajectoryOptimizerParams{}, map, guess, 0.01).collisions, 0);
  const OptimizeResult r = optimize_trajectory(TrajectoryOptimizerParams{}, map, rest_to_rest(guess));
  EXPECT_EQ(r.status, OptimizeStatus::kSuccess) << r.detail;
  EXPECT_EQ(r.check.collisions, 0) << r.detail;
}

// Issue 14 item 4: a 0.35 m plank 0.3 m high (ramps at both ends) on the exact grid map leaves
// the robot centre two free cells across (|y| < 0.1 m) with its edges (steps, not inflated) as
// obstacle cells 0.1-0.2 m away, deep inside d_c (~0.79 m) everywhere. With J_o measured against
// the clearance the guess keeps there (corridor_clearance) the optimiser succeeds from the
// straight guess along the plank and stays on it; measured the old way it did not.
TEST(OptimizeTrajectory, SucceedsOnATwoCellPlankAndStaysOnIt) {
  Scenario s;
  s.name = "plank";
  s.bounds.min = Eigen::Vector2d(0, -3);
  s.bounds.max = Eigen::Vector2d(14, 3);
  s.terrain.emplace_back(Ramp{{1.0, 0.0}, {3.0, 0.0}, 0.35, 0.3});
  s.terrain.emplace_back(Plank{{3.0, 0.0}, {11.0, 0.0}, 0.35, 0.3});
  s.terrain.emplace_back(Ramp{{13.0, 0.0}, {11.0, 0.0}, 0.35, 0.3});
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  // The guess: the search's kind of path, on the middle of the plank at 0.5 m/s, from rest on the
  // plank to rest beyond the far ramp.
  const Trajectory guess = polyline({{4.0, 0.0}, {13.5, 0.0}}, 0.5);
  ASSERT_EQ(check_trajectory(TrajectoryOptimizerParams{}, map, guess, 0.01).collisions, 0);
  int free_cells = 0;
  for (double y = -0.3; y <= 0.3; y += 0.1) free_cells += map.in_collision(Eigen::Vector2d(7.0, y)) ? 0 : 1;
  ASSERT_EQ(free_cells, 2) << "the plank is not a 2-cell corridor on this map";
  TrajectoryOptimizerParams p;
  p.corridor_clearance = true;  // the option under test (off by default)
  p.collision_slack = 0.45;  // as the planner facade (kSampleSlackCells)
  const OptimizerInput in = rest_to_rest(guess, 1.0);
  const OptimizeResult r = optimize_trajectory(p, map, in);
  EXPECT_EQ(r.status, OptimizeStatus::kSuccess) << r.detail;
  EXPECT_EQ(r.check.collisions, 0) << r.detail;
  EXPECT_LE(r.check.max_vel, 1.05 * p.max_vel) << r.detail;
  EXPECT_LT(r.trajectory.duration(), guess.duration()) << "no faster than the guess";
  double worst = 0.0;
  for (double t = 0.0; t <= r.trajectory.duration(); t += 0.02) {
    const Eigen::Vector2d q = r.trajectory.position(t);
    if (q.x() < 3.2 || q.x() > 10.8) continue;
    worst = std::max(worst, std::abs(q.y()));
    const Eigen::Vector2i c = map.elevation().cell_of(q);
    ASSERT_GT(map.elevation().ground(c.x(), c.y()), 0.29) << "off the plank at t = " << t << ", y = " << q.y();
  }
  EXPECT_LT(worst, 0.1) << "left the plank's two free cells";
  RecordProperty("plank_max_offset_m", fmt_g(worst));
  // The old measure (the distance field alone) on the same input, for the record.
  TrajectoryOptimizerParams old = p;
  old.corridor_clearance = false;
  const OptimizeResult o = optimize_trajectory(old, map, in);
  std::printf("2-cell plank: corridor_clearance %s (%d iterations, %.2f s); distance field alone %s\n",
              to_string(r.status), r.iterations, r.trajectory.duration(), o.detail.c_str());
}

// guide_tube (issue 14 item 4): a guess diagonally up a 0.35 m ramp onto a plank, on the exact
// grid map. The floor beside the ramp and plank is blocked (the walkable surface next to it rises
// above its ground by more than a step) but is no obstacle cell, so J_o, pushing away from the
// edge cells, moves the result sideways off; the tube keeps every sample of the narrow stretch
// within the free half-width of the corridor it runs through. Property over seeded guesses with
// random lateral offsets (inside the two free cells) and speeds.
TEST(OptimizeTrajectory, TheGuideTubeKeepsTheResultOnARampAndPlank) {
  for (const bool CC : {false, true}) {
  Scenario s;
  s.name = "ramp";
  s.bounds.min = Eigen::Vector2d(-1, -3);
  s.bounds.max = Eigen::Vector2d(14, 3);
  s.terrain.emplace_back(Ramp{{1.0, 0.0}, {4.0, 0.0}, 0.35, 0.3});
  s.terrain.emplace_back(Plank{{4.0, 0.0}, {11.0, 0.0}, 0.35, 0.3});
  s.terrain.emplace_back(Ramp{{13.0, 0.0}, {11.0, 0.0}, 0.35, 0.3});
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> off(-0.04, 0.04), speed(0.3, 0.6);
  int with_tube_ok = 0, without_ok = 0, trials = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const double y = off(rng);
    const Trajectory guess = polyline({{0.0, 0.0}, {2.0, y}, {9.0, y}}, speed(rng));
    if (check_trajectory(TrajectoryOptimizerParams{}, map, guess, 0.01).collisions > 0) continue;
    ++trials;
    TrajectoryOptimizerParams p;
    p.collision_slack = 0.45;  // as the planner facade (kSampleSlackCells)
    p.corridor_clearance = CC;
    ASSERT_TRUE(p.guide_tube);  // the default
    const OptimizerInput in = rest_to_rest(guess, 1.0);
    TrajectoryCost cost(p, map, in);
    ASSERT_TRUE(cost.has_tube()) << "the guess runs through a corridor: the tube applies";
    const OptimizeResult r = optimize_trajectory(p, map, in);
    if (r.status == OptimizeStatus::kSuccess) ++with_tube_ok;
    EXPECT_EQ(r.check.collisions, 0) << "trial " << trial << ": " << r.detail;
    // On the plank itself (x in [4.2, 10.8]) every sample stays on its top.
    for (double t = 0.0; t <= r.trajectory.duration(); t += 0.02) {
      const Eigen::Vector2d q = r.trajectory.position(t);
      if (q.x() < 4.2 || q.x() > 8.8) continue;
      const Eigen::Vector2i c = map.elevation().cell_of(q);
      ASSERT_GT(map.elevation().ground(c.x(), c.y()), 0.29) << "trial " << trial << ": off the plank at t = " << t;
    }
    TrajectoryOptimizerParams no = p;
    no.guide_tube = false;
    if (optimize_trajectory(no, map, in).status == OptimizeStatus::kSuccess) ++without_ok;
  }
  ASSERT_GE(trials, 6);
  if (CC) EXPECT_EQ(with_tube_ok, trials);  // without corridor_clearance J_o's push into the limits remains (limits_violated)
  std::printf("ramp and plank (corridor_clearance %d): with the tube %d of %d optimised, without %d\n", CC, with_tube_ok, trials, without_ok);
  }
}

// The tube is nowhere when the guess runs between inflated obstacles only (J_o keeps those):
// the result is the one without it, bit for bit.
TEST(OptimizeTrajectory, TheGuideTubeLeavesGapsBetweenInflatedObstaclesAlone) {
  const DiscMap map = two_disc_map();
  const OptimizerInput in = rest_to_rest(polyline({{0, -1.0}, {10, 1.0}}, 0.5));
  TrajectoryOptimizerParams on;
  TrajectoryCost cost(on, map, in);
  EXPECT_FALSE(cost.has_tube());
  TrajectoryOptimizerParams off = on;
  off.guide_tube = false;
  EXPECT_EQ(optimize_trajectory(on, map, in).trajectory, optimize_trajectory(off, map, in).trajectory);
}

TEST(CheckTrajectory, CollisionSlackCountsOnlySamplesDeepInsideTheInflation) {
  // A straight pass 0.02 m inside the inflated disc: in_collision flags it, the deep test with a
  // slack of 0.45 cells (0.045 m) does not, and 0.1 cells (0.01 m) does again.
  DiscMap map;
  map.discs = {{{5.0, 0.0}, 0.5}};
  const Trajectory pass = polyline({{0, 0.78}, {10, 0.78}}, 1.0);  // clearance 0.28 < inflation 0.3
  TrajectoryOptimizerParams p;
  EXPECT_GT(check_trajectory(p, map, pass, 0.01).collisions, 0);
  p.collision_slack = 0.45;
  EXPECT_EQ(check_trajectory(p, map, pass, 0.01).collisions, 0);
  p.collision_slack = 0.1;
  EXPECT_GT(check_trajectory(p, map, pass, 0.01).collisions, 0);
}

TEST(OptimizeTrajectory, StopCallbackEndsTheSolveEarlyWithAPostCheckedResult) {
  const DiscMap map = two_disc_map();
  const OptimizerInput in = rest_to_rest(polyline({{0, 0}, {3, -1.2}, {7, 1.0}, {10, 0}}, 0.5));
  int polls = 0;
  const OptimizeResult r = optimize_trajectory(TrajectoryOptimizerParams{}, map, in, [&polls] { return ++polls >= 5; });
  EXPECT_EQ(r.solver_status, LbfgsStatus::kCanceled);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_EQ(r.restarts, 0);
  EXPECT_FALSE(r.trajectory.empty());
  // The early result is post-checked like any other: success only when collision-free.
  if (r.status == OptimizeStatus::kSuccess) {
    EXPECT_EQ(r.check.collisions, 0);
  }
  EXPECT_EQ(r.check, check_trajectory(TrajectoryOptimizerParams{}, map, r.trajectory, 0.01));
}

TEST(OptimizeTrajectory, DegenerateInputsGiveFiniteResults) {
  DiscMap map;
  map.bumps = {{{0.0, 0.0}, 1.0, 0.5}};  // terrain cost where the robot stands still (||v|| = 0)
  const TrajectoryOptimizerParams p;
  // A single piece, from rest.
  {
    OptimizerInput in;
    in.tail.col(0) << 4.0, 1.0;
    in.durations = Eigen::VectorXd::Constant(1, 3.0);
    in.waypoints.resize(2, 0);
    const OptimizeResult r = optimize_trajectory(p, map, in);
    EXPECT_EQ(r.status, OptimizeStatus::kSuccess) << r.detail;
    EXPECT_TRUE(std::isfinite(r.trajectory.duration()));
    EXPECT_LT((r.trajectory.position(r.trajectory.duration()) - Eigen::Vector2d(4.0, 1.0)).norm(), 1e-6);
  }
  // Coincident waypoints and start = goal, all at rest.
  {
    OptimizerInput in;
    in.head.col(0) << 1.0, 1.0;
    in.tail.col(0) << 1.0, 1.0;
    in.waypoints = Eigen::Matrix2Xd::Ones(2, 3);
    in.durations = Eigen::VectorXd::Constant(4, 0.5);
    const OptimizeResult r = optimize_trajectory(p, map, in);
    EXPECT_NE(r.status, OptimizeStatus::kNumericalFailure) << r.detail;
    EXPECT_NE(r.status, OptimizeStatus::kInvalidInput) << r.detail;
    for (const PolyPiece& piece : r.trajectory.pieces) {
      EXPECT_TRUE(piece.coeffs.allFinite());
      EXPECT_GT(piece.duration, 0.0);
    }
  }
  // Coincident waypoints on an otherwise normal problem.
  {
    OptimizerInput in;
    in.tail.col(0) << 5.0, 0.0;
    in.waypoints.resize(2, 3);
    in.waypoints << 2.0, 2.0, 2.0, 0.0, 0.0, 0.0;
    in.durations = Eigen::VectorXd::Constant(4, 1.5);
    const OptimizeResult r = optimize_trajectory(p, map, in);
    EXPECT_EQ(r.status, OptimizeStatus::kSuccess) << r.detail;
  }
}

TEST(OptimizeTrajectory, InvalidInputIsReportedWithTheReason) {
  const DiscMap map;
  const TrajectoryOptimizerParams p;
  OptimizerInput in;
  in.durations = Eigen::VectorXd::Constant(2, 1.0);
  in.waypoints.resize(2, 0);
  OptimizeResult r = optimize_trajectory(p, map, in);
  EXPECT_EQ(r.status, OptimizeStatus::kInvalidInput);
  EXPECT_NE(r.detail.find("expected 1 inner waypoints"), std::string::npos) << r.detail;
  in.waypoints = Eigen::Matrix2Xd::Zero(2, 1);
  in.durations(1) = -0.5;
  r = optimize_trajectory(p, map, in);
  EXPECT_EQ(r.status, OptimizeStatus::kInvalidInput);
  EXPECT_NE(r.detail.find("duration 1"), std::string::npos) << r.detail;
  in.durations(1) = 1.0;
  in.head(0, 1) = std::nan("");
  r = optimize_trajectory(p, map, in);
  EXPECT_EQ(r.status, OptimizeStatus::kInvalidInput);
  EXPECT_NE(r.detail.find("non-finite"), std::string::npos) << r.detail;
  EXPECT_TRUE(r.trajectory.empty());
  in.head(0, 1) = 1.5;  // faster than max_vel 1.0 at the start
  r = optimize_trajectory(p, map, in);
  EXPECT_EQ(r.status, OptimizeStatus::kInvalidInput);
  EXPECT_NE(r.detail.find("start velocity 1.5"), std::string::npos) << r.detail;
  in.head(0, 1) = 0.0;
  in.tail(1, 2) = -3.0;
  r = optimize_trajectory(p, map, in);
  EXPECT_EQ(r.status, OptimizeStatus::kInvalidInput);
  EXPECT_NE(r.detail.find("goal acceleration 3"), std::string::npos) << r.detail;
  EXPECT_THROW((void)make_optimizer_input(Trajectory{}), std::invalid_argument);
  EXPECT_THROW((void)make_optimizer_input(polyline({{0, 0}, {1, 0}}, 1.0), 0.0), std::invalid_argument);
}

TEST(MakeOptimizerInput, MergesPrimitivesIntoPiecesOfAboutTheRequestedLength) {
  // 40 short primitives along an L of 10 m total.
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k <= 20; ++k) pts.emplace_back(0.25 * k, 0.0);
  for (int k = 1; k <= 20; ++k) pts.emplace_back(5.0, 0.25 * k);
  const Trajectory guess = polyline(pts, 0.8);
  const OptimizerInput in = make_optimizer_input(guess, 0.75);
  EXPECT_EQ(in.durations.size(), 13);  // round(10 / 0.75)
  EXPECT_NEAR(in.durations.sum(), guess.duration(), 1e-9);
  EXPECT_GT(in.durations.minCoeff(), 0.0);
  EXPECT_LT((in.head.col(0) - Eigen::Vector2d(0, 0)).norm(), 1e-12);
  EXPECT_LT((in.head.col(1) - Eigen::Vector2d(0.8, 0)).norm(), 1e-12);
  EXPECT_LT((in.tail.col(0) - Eigen::Vector2d(5, 5)).norm(), 1e-9);
  // Waypoints lie on the L.
  for (Eigen::Index i = 0; i < in.waypoints.cols(); ++i) {
    const Eigen::Vector2d q = in.waypoints.col(i);
    EXPECT_TRUE(std::abs(q.y()) < 1e-9 || std::abs(q.x() - 5.0) < 1e-9) << q.transpose();
  }
  // A guess shorter than one piece gives one piece.
  EXPECT_EQ(make_optimizer_input(polyline({{0, 0}, {0.2, 0}}, 0.5), 0.75).durations.size(), 1);
}

}  // namespace
}  // namespace ptnav
