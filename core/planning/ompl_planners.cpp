#include "core/planning/ompl_planners.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace oc = ompl::control;

namespace ptnav {
namespace {

Eigen::Vector2d xy(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

// Positional path length for the 4-D control state space.
class PositionLengthObjective final : public ob::OptimizationObjective {
 public:
  explicit PositionLengthObjective(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {}
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override { return ob::Cost((xy(a) - xy(b)).norm()); }
};

// Goal: position within `radius` of the goal point.
class DiscGoal final : public ob::GoalRegion {
 public:
  DiscGoal(const ob::SpaceInformationPtr& si, const Eigen::Vector2d& goal, double radius) : ob::GoalRegion(si), goal_(goal) {
    setThreshold(radius);
  }
  double distanceGoal(const ob::State* s) const override { return (xy(s) - goal_).norm(); }

 private:
  Eigen::Vector2d goal_;
};

OmplResult plan_geometric(OmplPlanner which, const PlanningLimits& limits, const PlanningMap& map,
                          const Eigen::Vector2d& start, const Eigen::Vector2d& goal, const std::function<bool()>& should_stop,
                          const std::function<bool()>& finish_by) {
  OmplResult out;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  const Eigen::Vector2d lo = map.min_corner(), hi = map.max_corner();
  for (int k = 0; k < 2; ++k) {
    bounds.setLow(static_cast<unsigned>(k), lo(k));
    bounds.setHigh(static_cast<unsigned>(k), hi(k) - 1e-9);
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
  ss.setStateValidityChecker([&map](const ob::State* s) { return !map.in_collision(xy(s)); });
  si->setStateValidityCheckingResolution(0.9 * map.resolution() / space->getMaximumExtent());
  ob::ScopedState<> a(space), b(space);
  a[0] = start.x();
  a[1] = start.y();
  b[0] = goal.x();
  b[1] = goal.y();
  ss.setStartAndGoalStates(a, b, 0.5 * map.resolution());
  ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  if (which == OmplPlanner::kRrtStar) ss.setPlanner(std::make_shared<og::RRTstar>(si));
  else {
    auto bit = std::make_shared<og::BITstar>(si);
    bit->setPruning(false);  // see the header: a prune does not poll the termination condition
    ss.setPlanner(bit);
  }
  const ob::PlannerStatus status = ss.solve(ob::PlannerTerminationCondition(should_stop));
  out.detail = std::string(to_string(which)) + ": " + status.asString();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return out;
  og::PathGeometric path = ss.getSolutionPath();
  out.path_length = path.length();
  // Both simplifications keep the path valid, so either may be skipped when the budget is gone.
  og::PathSimplifier simplifier(si);
  bool simplified = false;
  const auto out_of_time = [&finish_by] { return finish_by && finish_by(); };
  if (!out_of_time()) {
    simplifier.reduceVertices(path);
    if (!out_of_time()) {
      simplifier.shortcutPath(path);
      simplified = true;
    }
  }
  std::vector<Eigen::Vector2d> points;
  for (std::size_t k = 0; k < path.getStateCount(); ++k) points.push_back(xy(path.getState(k)));
  // End exactly at the goal when that last hop is valid (it is within half a cell).
  if ((points.back() - goal).norm() > 1e-9 && si->checkMotion(path.getState(path.getStateCount() - 1), b.get())) {
    points.push_back(goal);
  }
  out.vertices = static_cast<int>(points.size());
  out.trajectory = time_parameterise_polyline(points, limits);
  out.solved = true;
  out.detail += (simplified ? ", simplified to " : ", budget spent: not fully simplified, ") + std::to_string(points.size()) +
                " vertices, rest-to-rest timing";
  return out;
}

OmplResult plan_sst(const OmplParams& params, const PlanningLimits& limits, const PlanningMap& map,
                    const Eigen::Vector2d& start, const Eigen::Vector2d& start_velocity, const Eigen::Vector2d& goal,
                    const std::function<bool()>& should_stop) {
  OmplResult out;
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds bounds(4);
  const Eigen::Vector2d lo = map.min_corner(), hi = map.max_corner();
  for (unsigned k = 0; k < 2; ++k) {
    bounds.setLow(k, lo(k));
    bounds.setHigh(k, hi(k) - 1e-9);
    bounds.setLow(k + 2, -limits.v_max);
    bounds.setHigh(k + 2, limits.v_max);
  }
  space->setBounds(bounds);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(-limits.a_max);
  cb.setHigh(limits.a_max);
  cspace->setBounds(cb);
  oc::SimpleSetup ss(cspace);
  const oc::SpaceInformationPtr& si = ss.getSpaceInformation();
  const double v_max = limits.v_max, a_max = limits.a_max;
  ss.setStateValidityChecker([&map, v_max](const ob::State* s) {
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    return std::hypot(r->values[2], r->values[3]) <= v_max * (1 + 1e-9) && !map.in_collision({r->values[0], r->values[1]});
  });
  ss.setStatePropagator([a_max](const ob::State* s, const oc::Control* c, double dt, ob::State* result) {
    const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
    const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    Eigen::Vector2d a(u[0], u[1]);
    if (a.norm() > a_max) a *= a_max / a.norm();
    auto* o = result->as<ob::RealVectorStateSpace::StateType>();
    o->values[0] = r->values[0] + r->values[2] * dt + 0.5 * a.x() * dt * dt;
    o->values[1] = r->values[1] + r->values[3] * dt + 0.5 * a.y() * dt * dt;
    o->values[2] = r->values[2] + a.x() * dt;
    o->values[3] = r->values[3] + a.y() * dt;
  });
  si->setPropagationStepSize(params.propagation_step);
  si->setMinMaxControlDuration(1, static_cast<unsigned>(params.max_control_steps));
  ob::ScopedState<> a(space);
  a[0] = start.x();
  a[1] = start.y();
  a[2] = start_velocity.x();
  a[3] = start_velocity.y();
  ss.setStartState(a);
  ss.setGoal(std::make_shared<DiscGoal>(si, goal, params.goal_radius));
  ss.getProblemDefinition()->setOptimizationObjective(std::make_shared<PositionLengthObjective>(si));
  auto planner = std::make_shared<oc::SST>(si);
  planner->setSelectionRadius(params.sst_selection_radius);
  planner->setPruningRadius(params.sst_pruning_radius);
  planner->setGoalBias(params.sst_goal_bias);
  ss.setPlanner(planner);
  const ob::PlannerStatus status = ss.solve(ob::PlannerTerminationCondition(should_stop));
  out.detail = std::string("sst: ") + status.asString();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return out;
  oc::PathControl& path = ss.getSolutionPath();
  const std::vector<ob::State*>& states = path.getStates();
  const std::vector<oc::Control*>& controls = path.getControls();
  const std::vector<double>& durations = path.getControlDurations();
  for (std::size_t k = 0; k < controls.size(); ++k) {
    const auto* r = states[k]->as<ob::RealVectorStateSpace::StateType>();
    const double* u = controls[k]->as<oc::RealVectorControlSpace::ControlType>()->values;
    Eigen::Vector2d acc(u[0], u[1]);
    if (acc.norm() > a_max) acc *= a_max / acc.norm();
    out.trajectory.pieces.push_back(constant_acceleration_piece({r->values[0], r->values[1]}, {r->values[2], r->values[3]}, acc, durations[k]));
    out.path_length += (xy(states[k + 1]) - xy(states[k])).norm();
  }
  out.vertices = static_cast<int>(controls.size());
  out.solved = !out.trajectory.empty();
  out.detail += ", " + std::to_string(controls.size()) + " controls, ends " +
                std::to_string((out.trajectory.position(out.trajectory.duration()) - goal).norm()) + " m from the goal";
  return out;
}

}  // namespace

const char* to_string(OmplPlanner planner) {
  switch (planner) {
    case OmplPlanner::kRrtStar: return "rrtstar";
    case OmplPlanner::kBitStar: return "bitstar";
    case OmplPlanner::kSst: return "sst";
  }
  return "unknown";
}

Trajectory time_parameterise_polyline(const std::vector<Eigen::Vector2d>& points, const PlanningLimits& limits) {
  Trajectory traj;
  const double v = limits.v_max, a = limits.a_max;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Eigen::Vector2d d = points[k + 1] - points[k];
    const double len = d.norm();
    if (len < 1e-12) continue;
    const Eigen::Vector2d u = d / len;
    if (len >= v * v / a) {  // trapezoid: accelerate, cruise, brake
      const double ta = v / a, tc = (len - v * v / a) / v;
      const Eigen::Vector2d p1 = points[k] + 0.5 * a * ta * ta * u;
      traj.pieces.push_back(constant_acceleration_piece(points[k], Eigen::Vector2d::Zero(), a * u, ta));
      if (tc > 1e-12) traj.pieces.push_back(constant_acceleration_piece(p1, v * u, Eigen::Vector2d::Zero(), tc));
      traj.pieces.push_back(constant_acceleration_piece(p1 + v * tc * u, v * u, -a * u, ta));
    } else {  // triangle
      const double ta = std::sqrt(len / a);
      traj.pieces.push_back(constant_acceleration_piece(points[k], Eigen::Vector2d::Zero(), a * u, ta));
      traj.pieces.push_back(constant_acceleration_piece(points[k] + 0.5 * len * u, a * ta * u, -a * u, ta));
    }
  }
  return traj;
}

OmplResult plan_with_ompl(OmplPlanner planner, const OmplParams& params, const PlanningLimits& limits,
                          const PlanningMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& start_velocity,
                          const Eigen::Vector2d& goal, const std::function<bool()>& should_stop,
                          const std::function<bool()>& finish_by) {
  if (!should_stop) throw std::invalid_argument("plan_with_ompl: should_stop is required (OMPL planners are anytime)");
  if (params.seed < 0) throw std::invalid_argument("plan_with_ompl: seed must be >= 0, got " + std::to_string(params.seed));
  if (params.seed > 0) {
    // See the header: reseeds OMPL's seed generator; silence its "already started" error.
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(params.seed));
    ompl::msg::setLogLevel(level);
  }
  if (planner == OmplPlanner::kSst) return plan_sst(params, limits, map, start, start_velocity, goal, should_stop);
  return plan_geometric(planner, limits, map, start, goal, should_stop, finish_by);
}

}  // namespace ptnav
