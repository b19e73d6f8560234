#include "core/navigation/target_rule.hpp"

#include "core/navigation/line_up_aim.hpp"

namespace ptnav {

namespace {

// T refined for the body-frame limits after the allocation (6) (issue 17 item 4): never shorter
// than the rule's own T.
void fit_body_limits(const TargetRuleParams& params, const Eigen::Vector3d& pose, NavTarget* target) {
  if (!params.local.body_limits || !target->valid) return;
  target->T = body_prescribed_time(params.law, params.local.limit_margin, Pose2{pose.x(), pose.y(), pose.z()},
                                   target->target_W, target->T);
}

// A new line-up target aimed (core/navigation/line_up_aim.hpp): the point between the staging
// point and the entry at which the law arrives heading along the corridor, timed as narrow_target
// times line-up targets.
void aim(const TargetRuleParams& params, const PtTimeBound& bound, const Eigen::Vector3d& pose, NavTarget* target) {
  auto time_of = [&](double r0) { return narrow_prescribed_time(bound, r0, bound.min_time, params.narrow.line_up_speed); };
  const LineUpAim a = aim_line_up(params.law, Pose2{pose.x(), pose.y(), pose.z()}, target->stage_W, target->entry_W,
                                  target->heading, kLineUpAimStep, time_of);
  if (a.heading_error < 0.0) return;  // no candidate: keep the rule's target
  target->target_W = a.target;
  target->T = a.T;
}

}  // namespace

NavTarget next_nav_target(const TargetRuleParams& params, const std::vector<CorridorSample>* corridor,
                          const Trajectory& tr, double t, const Eigen::Vector3d& pose, const NavTarget& cur,
                          bool new_plan) {
  const Eigen::Vector2d p = pose.head<2>();
  const bool time_up = cur.valid && t >= cur.t0 + cur.T;
  const bool reached = time_up || (cur.valid && (cur.target_W - p).norm() <= params.local.reach_radius);
  // Narrow terrain (a plank, a ramp, a doorway): a near target on the corridor's centre line at a
  // walking speed of narrow.speed, renewed when reached, on a new plan or when the robot enters
  // narrow terrain with a look-ahead target (or every retarget_period_s with periodic_retarget).
  NavTarget narrow;
  const PtTimeBound bound{params.law_limits.v_max, params.k_r, params.m, params.local.min_time};
  const bool is_narrow = corridor && narrow_target(params.narrow, bound, *corridor, tr, t, p, &narrow);
  if (is_narrow) {
    // A line-up target is kept to arrival, also through new plans and while the robot's path to
    // it bends off the centre line, as long as the plan lines up with the same entry: the heading
    // at arrival follows from the whole approach (NarrowTerrainParams::line_up), and a target
    // renewed on the way loses it. A change between line-up and corridor targets renews at once.
    // (A new plan's corridor record may miss the stretch's entry, or place it a few cm elsewhere:
    // the line-up goes on unless the robot is at the entry or the plan lines up with another one.)
    const bool at_entry = cur.line_up && (p - cur.entry_W).norm() <= kLineUpAtEntry;
    const bool other_entry = cur.line_up && narrow.line_up && (narrow.entry_W - cur.entry_W).norm() > kLineUpOtherEntry;
    if (cur.valid && cur.line_up && !reached && !at_entry && !other_entry) return cur;
    const bool periodic = !cur.line_up && (params.narrow.periodic_retarget || narrow_steers(params.narrow)) &&
                          t >= cur.t0 + params.narrow.retarget_period_s;
    const bool switched = cur.line_up != narrow.line_up || other_entry;
    const bool stale = !cur.valid || new_plan || reached || !cur.narrow || periodic || switched;
    if (!stale) return cur;
    // Reached, and the rule's next target is within reach too (it waits short of a blocked point,
    // or its fitted line ends beside the robot): keep the current one rather than set a new
    // target every tick, each "reached" at once (bridge, 2026-12-25: 1 000 such targets in 2.5 s
    // at the ramp's foot, which filled the arrival statistics).
    if (cur.valid && cur.narrow && !new_plan && !time_up && !switched && !periodic && !cur.final &&
        (narrow.target_W - p).norm() <= params.local.reach_radius)
      return cur;
    if (narrow.line_up) aim(params, bound, pose, &narrow);
    fit_body_limits(params, pose, &narrow);
    return narrow;
  }
  // Elsewhere: keep the target until its time is up (renew_at_T; or also until it is reached) or
  // a new plan comes; hold the goal itself.
  const bool renew = params.local.renew_at_T ? time_up : reached;
  if (cur.valid && !new_plan && !renew) return cur;
  if (cur.valid && cur.final && !new_plan) return cur;  // the goal itself: hold it (the law's (9) after T)
  const LocalTarget lt =
      choose_local_target(params.local, params.law_limits, params.k_r, params.m, tr, t - tr.start_time, p);
  if (!lt.feasible) return NavTarget{};
  NavTarget out;
  out.valid = true;
  out.target_W = lt.position;
  out.T = lt.T;
  out.t0 = t;
  out.final = lt.is_goal;
  fit_body_limits(params, pose, &out);
  return out;
}

}  // namespace ptnav
