#include "core/navigation/target_rule.hpp"

#include <cmath>

#include "core/control/reactive_laws.hpp"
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
// A robot more than kLineUpViaFrom from the staging point, for which even the aimed target leaves
// more than kLineUpViaAbove at the entry, gets a via point instead when one scores better
// (aim_line_up_via; `vias` from the corridor record; none after a via for the same entry).
void aim(const TargetRuleParams& params, const PtTimeBound& bound, const Eigen::Vector3d& pose,
         const std::vector<Eigen::Vector2d>* vias, NavTarget* target) {
  auto time_of = [&](double r0) { return narrow_prescribed_time(bound, r0, bound.min_time, params.narrow.line_up_speed); };
  const Pose2 p{pose.x(), pose.y(), pose.z()};
  const LineUpAim a = aim_line_up(params.law, p, target->stage_W, target->entry_W, target->heading, kLineUpAimStep, time_of);
  if (a.heading_error < 0.0) return;  // no candidate: keep the rule's target
  target->target_W = a.target;
  target->T = a.T;
  const bool used_here = target->via_used && (target->via_entry_W - target->entry_W).norm() <= kLineUpViaMemory;
  if (!vias || vias->empty() || used_here || a.heading_error <= kLineUpViaAbove ||
      (target->stage_W - pose.head<2>()).norm() < kLineUpViaFrom)
    return;
  const LineUpVia v = aim_line_up_via(params.law, p, *vias, target->stage_W, target->entry_W, target->heading,
                                      kLineUpViaPerMetre, time_of);
  if (v.heading_error < 0.0 || v.score >= a.heading_error) return;
  target->target_W = v.target;
  target->T = v.T;
  target->via = true;
}

// A via point is used once per entry (kLineUpViaMemory): the memory passes from each target to the
// next (a robot that reached its via and then met a new plan with a slightly different entry went
// round a second and a third via, 100 s, the bridge from (-5, -4, 0.3), 2026-12-25).
void inherit_via(const NavTarget& cur, NavTarget* next) {
  if (!cur.valid) return;
  next->via_used = cur.via || cur.via_used;
  next->via_entry_W = cur.via ? cur.entry_W : cur.via_entry_W;
}

// The via points of the entry a line-up target lines up with (nullptr: none recorded).
const std::vector<Eigen::Vector2d>* vias_of(const std::vector<CorridorSample>* corridor, const NavTarget& target) {
  if (!corridor) return nullptr;
  for (const CorridorSample& c : *corridor)
    if (c.entry && (c.entry_point - target.entry_W).norm() < 1e-9) return &c.vias;
  return nullptr;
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
  // A via point lies off the plan by design: it is held to arrival or its T also through plans
  // whose record shows no narrow terrain near the robot (walking to it, the robot leaves the plan,
  // and the new plan from there may not reach narrow terrain within the rule's window), unless a
  // plan lines up with another entry. (Dropped at each such plan, the robot went back and forth
  // between the via and the plan for 150 s: the bridge from (-6, 4, -0.3), 2026-12-25.)
  if (cur.valid && cur.via && !reached &&
      !(is_narrow && narrow.line_up && (narrow.entry_W - cur.entry_W).norm() > kLineUpOtherEntry))
    return cur;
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
    inherit_via(cur, &narrow);
    if (narrow.line_up) aim(params, bound, pose, vias_of(corridor, narrow), &narrow);
    fit_body_limits(params, pose, &narrow);
    return narrow;
  }
  // Elsewhere: keep the target until its time is up (renew_at_T; or also until it is reached) or
  // a new plan comes; hold the goal itself.
  const bool renew = params.local.renew_at_T ? time_up : reached;
  // A held target the robot was pushed away from (farther than the law's own solution by
  // retime_deviation): set again from here with a new T, the plan's time of it kept.
  if (params.local.renew_at_T && params.local.retime_deviation > 0.0 && cur.valid && !new_plan && !renew &&
      !cur.final && !cur.narrow && cur.r0 > 0.0 && t > cur.t0) {  // (!renew: before t0 + T)
    const double tau = t - cur.t0;
    const double c = pt_rate_constant(params.k_r, params.m, cur.T);
    const double r_nom = cur.r0 * std::exp(-c * pt_phi_increment(params.m, cur.T, 0.0, tau));
    const double r = (cur.target_W - p).norm();
    if (r - r_nom > params.local.retime_deviation) {
      const double T = feasible_prescribed_time(r, params.law_limits.v_max, params.k_r, params.m, params.local.min_time);
      if (T > 0.0) {
        NavTarget out = cur;
        out.t0 = t;
        out.T = T;
        out.r0 = r;
        out.clock_slip = 0.0;
        out.retimed = true;
        fit_body_limits(params, pose, &out);
        return out;
      }
    }
  }
  if (cur.valid && !new_plan && !renew) return cur;
  if (cur.valid && cur.final && !new_plan) return cur;  // the goal itself: hold it (the law's (9) after T)
  // A target held to its T that outran its time on the plan: the plan's clock is held back to
  // where that target lay on it (LocalTargetParams::hold_plan_clock).
  double clock = tr.clock(t), slip = 0.0;
  if (params.local.renew_at_T && params.local.hold_plan_clock && cur.valid && !new_plan && time_up && !cur.narrow &&
      cur.plan_time >= 0.0 && clock > cur.plan_time) {
    slip = clock - cur.plan_time;
    clock = cur.plan_time;
  }
  const LocalTarget lt = choose_local_target(params.local, params.law_limits, params.k_r, params.m, tr, clock, p);
  if (!lt.feasible) return NavTarget{};
  NavTarget out;
  out.valid = true;
  out.plan_time = lt.trajectory_time;
  out.clock_slip = slip;
  out.r0 = (lt.position - p).norm();
  out.target_W = lt.position;
  out.T = lt.T;
  out.t0 = t;
  out.final = lt.is_goal;
  inherit_via(cur, &out);
  fit_body_limits(params, pose, &out);
  return out;
}

}  // namespace ptnav
