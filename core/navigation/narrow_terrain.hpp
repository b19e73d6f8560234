#pragma once
// Tracking on narrow terrain (a plank, a ramp, a doorway). Where the free interval across the
// trajectory (the planning map's free cells along its normal) is narrower than `width`, the rule
// chooses the local targets and T the law gets; by default the law (6)/(7) itself runs unmodified
// (issue 17). The target lies `look_ahead` from the robot in the direction of the corridor's fitted
// centre line turned towards that line by atan(steer_gain * offset) (an addition to the paper's
// choice of target: the bearing of a near centre-line point, at the distance where allocation (6)
// turns rather than strafes), renewed every retarget_period_s, its T chosen so that the PT law
// starts at `speed`. With steer_gain 0 it is the centre-line point look_ahead on, renewed at
// arrival, at T or on a new plan. With heading_hold (an addition, the default before issue 17)
// the controller instead replaces the law's omega by a hold of the corridor's heading towards a
// centre-line target hold_look_ahead on.
// On the A1 the feet stand at y = ±0.13 m (the thigh planes of the URDF), so on a 0.35 m plank the
// trunk centre must stay within ±0.045 m of the centre line.
//
// Two halves: annotate_corridor() reads the map (on the planning side, when a plan is made or the
// map changes) and records, per trajectory sample, the centre of the free interval; narrow_target()
// reads only that record (on the control side, every tick). Pure functions of their arguments.
#include <vector>

#include <Eigen/Core>

#include "core/mapping/elevation_map.hpp"
#include "core/navigation/nav_target.hpp"
#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"

namespace ptnav {

// Tunables of the narrow-terrain rule (config key `narrow_terrain`).
struct NarrowTerrainParams {
  bool enabled{true};              // use the narrow-terrain rule at all
  double width{0.6};               // free interval narrower than this is narrow: the 2 × 0.3 m footprint radius [m]
  double search_half_width{0.5};   // how far along the normal the interval is searched [m]
  // Target distance [m] with the law unmodified (heading_hold false): about 1.0 = sqrt(alpha).
  // Allocation (6) corrects the bearing delta by turning and by strafing in the ratio
  // r^2 cos^2(delta) : alpha (alpha = 1 m^2), so a near target (0.35 m) gets mostly strafing and a
  // heading error stays (bridge, issue 17: a centre-line target 0.35 or 0.7 m on falls; 1.0 m on,
  // renewed at arrival, crosses from 3 of 13 start poses). The turning rate the law gives for a
  // bearing delta at initial speed v is v r delta / (r^2 + alpha), largest at r = sqrt(alpha).
  double look_ahead{1.0};
  // With heading_hold: the centre-line target this far on (about the trunk's half length + 0.1) [m].
  double hold_look_ahead{0.35};
  // Lateral steering of the target (the law unmodified, an addition to the paper's target choice):
  // the target lies look_ahead from the robot in the corridor's direction turned towards the
  // centre line by atan(steer_gain * y) (y the robot's signed offset from the fitted centre line,
  // at most steer_max), renewed every retarget_period_s. Its bearing is that of a centre-line point
  // 1/steer_gain ahead (pure pursuit with a short look-ahead, which brings the robot onto the line
  // within about a metre), but at r = look_ahead the allocation (6) turns rather than strafes. On the
  // linearised walk (r = alpha = 1, law speed v) y and the heading error decay as exp(-lambda s) per metre s
  // walked, lambda = 1.5 and 2 at steer_gain 6. 0: the target is the centre-line point look_ahead on, renewed
  // at arrival (the simplest reading; planner.literal sets it).
  double steer_gain{6.0};          // [1/m]
  double steer_max{0.7};           // [rad]
  double speed{0.25};              // the law's initial speed towards each target (half the planner's 0.5 m/s) [m/s]
  double retarget_period_s{0.2};   // with periodic_retarget or steering: a new target this often [s]
  // true: a new narrow-terrain target every retarget_period_s (before issue 14; implied by steering,
  // whose target moves with the robot). false and no steering: only when the current one is reached
  // (within reach_radius or at t0 + T), on a new plan, or on entering narrow terrain from a
  // look-ahead target, so the law (7) runs each target to its T as the paper has it.
  bool periodic_retarget{false};
  // false: the paper's law (6)/(7) runs unmodified on narrow terrain; the rule only chooses which
  // targets (steered towards the centre line, look_ahead on) and which T (params.speed) it gets,
  // and the heading follows from the law driving the bearing delta to 0. Not the default: measured
  // on the bridge (tests/bench/bridge_starts.sh, 2026-12-25) 11 of 13 start poses cross with the
  // line-up below, its via points and NavigatorParams::keep_narrow_plan_on_failure (9 without the
  // via points, 7 without either, 11 before the optimiser's guide tube, 12 before the line-up was
  // limited to narrow surfaces), 2 of 13 without the line-up, against 13 of 13 with the hold. Why no choice of target can stand in for the hold:
  // the allocation (6) with equal gains on r and delta gives omega / v_y = r cos(delta) / alpha, so
  // for any target ahead the law turns towards the side it strafes to; the hold strafes back onto
  // the centre line while turning the other way, to the corridor's heading, which no target gives.
  // And for pi/2 < |delta| < 2.03 rad (sin(delta) + delta cos(delta) > 0, the target behind the
  // robot's side) the law even turns away from it. Before the via points, four starts came down to
  // the ramp from its +y side, reached the staging point at 1.6-1.9 rad to the axis and entered the
  // ramp 0.25-1.1 rad off its heading: with the feet at ±0.13 m and the hips 0.18 m ahead and
  // behind, a heading error of 0.2 rad leaves the trunk 1 cm either side of the centre line on a
  // 0.35 m ramp. The two that still fall: (-6.5, 3.5, 0.3), where a sensed-map narrowing 1.7 m
  // beside the ramp puts the robot "in" narrow terrain before any line-up (steered targets along a
  // tilted fit lead it onto the ramp's foot diagonally), and (-4.5, 1, -1), 1.2 m from the foot and
  // turned 1 rad away from it.
  // true (the default; an addition to the paper): the controller replaces the
  // law's omega by a heading hold along the corridor and scales its translation by cos^2 of the
  // heading error (core/control/heading_hold.hpp); the target is then the centre-line point
  // hold_look_ahead on (no steering).
  bool heading_hold{true};
  // Line-up before narrow terrain, the law unmodified (an addition to the paper's choice of target):
  // when the plan enters a narrow surface (a ramp, a plank: CorridorSample::surface within
  // kLineUpSurfaceWithin of the stretch's start) within line_up_range ahead and the robot stands more than
  // line_up_tolerance off the extension of its centre line, the law first gets a line-up target on
  // that extension between the staging point line_up before the entry (the segment checked free on
  // the planning map) and the entry: the point from which it reaches the entry heading along the
  // corridor (aimed by prediction, core/navigation/line_up_aim.hpp); then the entry itself. Each is
  // held to arrival, also through new plans that line up with the same entry.
  // Why the staging distance is 2.33 sqrt(alpha): with k_r = k_delta the PT law (7) keeps
  // delta / r at its initial value delta0 / r0 while the target is held, and the allocation (6)
  // turns the heading at d(psi)/ds = 2 f delta / r and the line of sight at d(theta)/ds =
  // (2 f - 1) delta / r per metre s walked, f = r^2 / (r^2 + alpha) (small delta). At arrival
  // (delta = 0) the heading is therefore theta0 + (delta0 / r0) (r0 - 2 sqrt(alpha) atan(r0 / sqrt(alpha))):
  // for r0 = x sqrt(alpha) with x = 2 atan(x), i.e. x = 2.331, the robot arrives with its heading
  // along the line of sight from where it started, whatever its heading there. From the staging
  // point on the centre line's extension that line is the corridor's axis: the approach fixes the
  // heading. (At r0 = 1.2 m instead 46 % of the heading error at the staging point is left.)
  // A robot that comes from beside or ahead of the staging point reaches it turned by up to 1.9 rad,
  // beyond what that approach corrects: it goes through a via point first (core/navigation/line_up_aim.hpp,
  // aim_line_up_via; CorridorSample::vias), once per entry.
  // The value is for reactive.alpha = 1 (the paper's); scale it by sqrt(alpha). 0: off.
  double line_up{2.33};            // [m]
  double line_up_tolerance{0.12};  // [m]
  double line_up_range{4.5};       // narrow terrain this far ahead of the robot along the plan [m]
  double line_up_speed{0.5};       // the law's initial speed towards a line-up target (open floor) [m/s]
  double shadow_radius{1.2};       // sensed maps: unknown cells beside raised known cells within this distance of
                                   // the robot count as drops (inside the lowest LiDAR ring, 0.4 m / tan 15° ≈ 1.5 m) [m]
  bool operator==(const NarrowTerrainParams&) const = default;
};

// Whether the rule steers its target (steer_gain > 0 without heading_hold): then it is renewed
// every retarget_period_s.
[[nodiscard]] inline bool narrow_steers(const NarrowTerrainParams& p) { return !p.heading_hold && p.steer_gain > 0.0; }

// One sample of the corridor record of a trajectory.
struct CorridorSample {
  double t{0.0};                   // trajectory time of the sample [s, from its start]
  Eigen::Vector2d centre{0, 0};    // centre of the free interval across the trajectory (the point itself if not narrow) [m]
  bool narrow{false};              // the free interval is narrower than NarrowTerrainParams::width
  bool blocked{false};             // the trajectory point itself is in collision on the map
  bool surface{false};             // narrow, and the walkable surface itself is narrow there (surface_centre(): a plank,
                                   // a ramp), not only the free interval between obstacles (a gap between two trees)
  // On the first sample of a narrow stretch (see NarrowTerrainParams::line_up): the entry point on
  // the stretch's fitted centre line, that line's direction, and the staging point line_up before
  // the entry (the straight segment staging -> entry free on the planning map).
  bool entry{false};
  Eigen::Vector2d entry_point{0, 0};
  Eigen::Vector2d entry_axis{1, 0};
  Eigen::Vector2d stage{0, 0};
  // … and the via points for a line-up from the side (core/navigation/line_up_aim.hpp,
  // aim_line_up_via): beside and behind the staging point (kLineUpViaBack x kLineUpViaSide), each
  // free on the planning map with the straight segment from it to the staging point.
  std::vector<Eigen::Vector2d> vias;
  bool operator==(const CorridorSample&) const = default;
};

// Sampling of the corridor record and the fixed margins of the rule.
inline constexpr double kCorridorDt = 0.05;      // corridor samples this far apart in trajectory time [s]
inline constexpr double kCorridorBehind = 1.0;   // intervals searched from this long before the sample nearest the robot [s]
inline constexpr double kCorridorAhead = 4.0;    // … to this long after it (the target looks no further) [s]
inline constexpr double kCorridorAheadLineUp = 10.0;  // … with the line-up on (NarrowTerrainParams::line_up) [s]
inline constexpr double kNarrowApproach = 1.0;   // line up with narrow terrain this far past the target [m]
inline constexpr double kNarrowBehindFraction = 0.25;  // a target less than this part of the look-ahead ahead of the robot is walked on
inline constexpr double kNarrowFitMargin = 0.5;   // centre-line fit: this far behind the robot and past the target [m]
inline constexpr double kLineUpAtEntry = 0.15;    // a line-up ends this close to its entry, i.e. on it (the corridor rule takes over) [m]
inline constexpr double kLineUpOtherEntry = 0.5;  // an entry this far from the line-up's is another one [m]
inline constexpr double kLineUpSurfaceWithin = 4.0;  // a line-up only for a stretch whose surface is narrow this soon (CorridorSample::surface) [m]
inline constexpr double kLineUpAimStep = 0.2;     // aimed line-up targets: candidates this far apart [m]
// Via points (CorridorSample::vias): this far behind the staging point along the axis, and this far
// to either side of it [m]; used when the aimed line-up leaves more than kLineUpViaAbove at the
// entry and a via's score (its predicted error plus kLineUpViaPerMetre per metre of detour) is lower.
inline constexpr double kLineUpViaBack[] = {0.5, 1.0, 1.5, 2.0};
inline constexpr double kLineUpViaSide[] = {-2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0};
inline constexpr double kLineUpViaAbove = 0.3;     // [rad]
inline constexpr double kLineUpViaPerMetre = 0.1;  // [rad/m]
inline constexpr double kLineUpViaFrom = 1.0;      // only for a robot at least this far from the staging point [m]
inline constexpr double kLineUpViaMemory = 1.0;    // one via per entry: entries this close are the same one [m]

// The straight line through `pts` (at least 5) along their principal axis: their mean and the
// unit direction of the largest eigenvalue of their scatter. False (outputs untouched) when fewer
// points, or when they spread no more than `min_spread` (rms along the axis) [m].
[[nodiscard]] bool principal_axis(const std::vector<Eigen::Vector2d>& pts, double min_spread, Eigen::Vector2d* mean,
                                  Eigen::Vector2d* dir);

// The middle of the walkable surface of `elevation` under q across the unit direction n: from q's
// cell along ±n (steps of a tenth of a cell) while the cells are known and level with their
// neighbour (ground difference below the map's step_critical); unknown cells neither extend nor
// end the surface unless they run to the end of the search. False when q's cell is unknown, a side
// is not bounded within params.search_half_width, or the surface is not narrower than params.width.
[[nodiscard]] bool surface_centre(const NarrowTerrainParams& params, const ElevationMap& elevation,
                                  const Eigen::Vector2d& q, const Eigen::Vector2d& n, Eigen::Vector2d* out);

// The corridor record of `trajectory` (every kCorridorDt of its time, end included) for a robot at
// `robot` at sim time t: per sample, whether the free interval of `map` across the trajectory is
// narrow and its centre (the surface_centre() of `elevation` where that is defined). Intervals are
// searched only within [−kCorridorBehind, +kCorridorAhead] of the sample nearest the robot.
std::vector<CorridorSample> annotate_corridor(const NarrowTerrainParams& params, const PlanningMap& map,
                                              const ElevationMap& elevation, const Trajectory& trajectory, double t,
                                              const Eigen::Vector2d& robot);

// The PT law's bound on a target's T (core/planning/local_target.hpp, feasible_prescribed_time).
struct PtTimeBound {
  double v_max{1.0};     // the law's speed limit [m/s]
  double k_r{0.01};      // k_r of eq. (7a) [1/s]
  int m{1};              // m of eq. (7)
  double min_time{0.5};  // never prescribe less [s]
  bool operator==(const PtTimeBound&) const = default;
};

// T of a narrow-terrain target r0 away: the rule's bound (feasible_prescribed_time, no less than
// min_time), and no shorter than the T at which the law starts at `speed` (its initial speed is
// (k_r + (1 + m)/T)·r0). Negative when the bound is infeasible.
[[nodiscard]] double narrow_prescribed_time(const PtTimeBound& bound, double r0, double min_time, double speed);

// The narrow-terrain target at sim time t for a robot at p, from the corridor record of
// `trajectory`: from the sample nearest the robot (within ±5 s of the trajectory's clock), the
// centre-line point params.look_ahead further on (never past a sample now blocked), projected on
// the principal axis of the narrow samples around it; T so that the law starts at params.speed;
// the heading along that axis. Also when narrow terrain starts within kNarrowApproach past it (the
// robot lines up before it gets there). False when the rule does not apply there.
[[nodiscard]] bool narrow_target(const NarrowTerrainParams& params, const PtTimeBound& bound,
                                 const std::vector<CorridorSample>& corridor, const Trajectory& trajectory, double t,
                                 const Eigen::Vector2d& p, NavTarget* out);

}  // namespace ptnav
