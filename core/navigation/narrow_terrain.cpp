#include "core/navigation/narrow_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Eigenvalues>

#include "core/planning/local_target.hpp"

namespace ptnav {

bool principal_axis(const std::vector<Eigen::Vector2d>& pts, double min_spread, Eigen::Vector2d* mean,
                    Eigen::Vector2d* dir) {
  if (pts.size() < 5) return false;
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& q : pts) m += q;
  m /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& q : pts) cov += (q - m) * (q - m).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double largest = eig.eigenvalues()(1);
  if (!(largest > 1e-9 && std::sqrt(largest / static_cast<double>(pts.size())) > min_spread)) return false;
  *mean = m;
  *dir = eig.eigenvectors().col(1);
  return true;
}

bool surface_centre(const NarrowTerrainParams& params, const ElevationMap& e, const Eigen::Vector2d& q,
                    const Eigen::Vector2d& n, Eigen::Vector2d* out) {
  const double step = e.params().step_critical, ds = 0.1 * e.resolution();
  const Eigen::Vector2i c0 = e.cell_of(q);
  if (!e.contains(c0.x(), c0.y()) || !e.known(c0.x(), c0.y())) return false;
  // Unknown cells (a gap in the sweeps on the plank top, or the unseen side of a drop) neither
  // extend nor end the surface: it ends at the last level known cell before a step, or before
  // unknown cells that run to the end of the search.
  auto walk = [&](double sign, double* d) {
    Eigen::Vector2i last = c0;  // the last known level cell
    double d_last = 0.0, u = 0.0;
    for (; u + ds <= params.search_half_width; u += ds) {
      const Eigen::Vector2i c2 = e.cell_of(q + sign * (u + ds) * n);
      if (!e.contains(c2.x(), c2.y())) break;
      if (c2 == last) {
        d_last = u + ds;
        continue;
      }
      if (!e.known(c2.x(), c2.y())) continue;
      if (std::abs(e.ground(c2.x(), c2.y()) - e.ground(last.x(), last.y())) >= step) {
        *d = d_last;
        return true;
      }
      last = c2;
      d_last = u + ds;
    }
    *d = d_last;
    return d_last + e.resolution() < u;  // ended in unknown cells: bounded at the last known one
  };
  double a = 0.0, b = 0.0;
  if (!walk(1.0, &a) || !walk(-1.0, &b) || a + b >= params.width) return false;
  *out = q + 0.5 * (a - b) * n;
  return true;
}

namespace {

// The entries of the narrow stretches of a corridor record (NarrowTerrainParams::line_up): for
// the first sample of each stretch, the centre line fitted to its first metre, the entry on it and
// the staging point line_up before it, kept when the segment between them is free on `map` (else
// at the largest free distance down to a third of line_up).
void mark_entries(const NarrowTerrainParams& params, const PlanningMap& map, std::vector<CorridorSample>* record) {
  std::vector<CorridorSample>& c = *record;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].narrow || (i > 0 && c[i - 1].narrow)) continue;
    // Only where the walkable surface itself is narrow within the stretch's first kLineUpSurfaceWithin:
    // a ramp or plank, whose sides are drops the feet must not cross. Between obstacles on open
    // floor (a gap between a rock and a tree) the plan keeps the body clear at any heading, and a
    // line-up there only cost time (grassland, law unmodified: 87.3 s against 69.1 s with the
    // heading hold, the robot sent 1.9 m back to a staging point beside a gap it had nearly reached).
    {
      double along = 0.0;
      bool surface = false;
      for (std::size_t j = i; j < c.size() && along < kLineUpSurfaceWithin && !surface; ++j) {
        if (j > i) along += (c[j].centre - c[j - 1].centre).norm();
        surface = c[j].narrow && c[j].surface;
      }
      if (!surface) continue;
    }
    // The line through the stretch from 0.4 m to 4 m in: where the plan comes in diagonally, its
    // first narrow samples lie between an inflated obstacle and the stretch's side, off its line,
    // and a fit to its first 2 m only was tilted by up to 0.5 rad (the bridge, 2026-12-22).
    auto fit = [&](double from, double to, Eigen::Vector2d* mean, Eigen::Vector2d* dir) {
      std::vector<Eigen::Vector2d> pts;
      double along = 0.0;
      for (std::size_t j = i; j < c.size() && along < to; ++j) {
        if (j > i) along += (c[j].centre - c[j - 1].centre).norm();
        if (c[j].narrow && along >= from) pts.push_back(c[j].centre);
      }
      return principal_axis(pts, 0.05, mean, dir);
    };
    Eigen::Vector2d mean, dir;
    if (!fit(0.4, 4.0, &mean, &dir) && !fit(0.0, 1.0, &mean, &dir)) continue;
    if (dir.dot(c[std::min(i + 10, c.size() - 1)].centre - c[i].centre) < 0.0) dir = -dir;
    const Eigen::Vector2d entry = mean + dir * dir.dot(c[i].centre - mean);
    for (double L = params.line_up; L >= params.line_up / 3.0 - 1e-9; L -= 0.2) {
      bool free = true;  // every 5 cm from 0.1 m out, and the staging point itself
      for (double u = 0.1; free; u += 0.05) {
        free = !map.in_collision(entry - std::min(u, L) * dir);
        if (u >= L) break;
      }
      if (!free) continue;
      c[i].entry = true;
      c[i].entry_point = entry;
      c[i].entry_axis = dir;
      c[i].stage = entry - L * dir;
      // Via points: free, with a free straight segment to the staging point (every 5 cm; the
      // staging point itself was checked above).
      const Eigen::Vector2d normal(-dir.y(), dir.x());
      for (const double back : kLineUpViaBack)
        for (const double side : kLineUpViaSide) {
          const Eigen::Vector2d v = c[i].stage - back * dir + side * normal;
          const double len = (c[i].stage - v).norm();
          bool blocked = map.in_collision(v);
          if (!blocked) (void)free_extent(map, v, (c[i].stage - v) / len, len, 0.05, &blocked);
          if (!blocked) c[i].vias.push_back(v);
        }
      break;
    }
  }
}

}  // namespace

std::vector<CorridorSample> annotate_corridor(const NarrowTerrainParams& params, const PlanningMap& map,
                                              const ElevationMap& elevation, const Trajectory& tr, double t,
                                              const Eigen::Vector2d& robot) {
  std::vector<CorridorSample> out;
  const double end = tr.duration(), ds = 0.1 * map.resolution();  // 1 cm steps at 0.1 m cells
  const double clock = tr.clock(t);
  // The sample nearest the robot (within ±5 s of the trajectory's clock).
  double t_robot = std::clamp(clock, 0.0, end), best = std::numeric_limits<double>::infinity();
  for (double u = std::max(0.0, clock - 5.0); u <= std::min(end, clock + 5.0); u += kCorridorDt) {
    const double d = (tr.position(u) - robot).squaredNorm();
    if (d < best) {
      best = d;
      t_robot = u;
    }
  }
  // Every sample; the free interval across it only within the window around the robot.
  const bool line_up = params.line_up > 0.0 && !params.heading_hold;
  const double ahead = line_up ? kCorridorAheadLineUp : kCorridorAhead;
  for (double u = 0.0;; u += kCorridorDt) {
    const double tc = std::min(u, end);
    CorridorSample c;
    c.t = tc;
    const Eigen::Vector2d q = tr.position(tc);
    c.centre = q;
    Eigen::Vector2d v = tr.velocity(tc);
    if (v.norm() < 1e-3) v = tr.position(std::min(end, tc + 0.2)) - tr.position(std::max(0.0, tc - 0.2));
    const bool in_window = tc >= t_robot - kCorridorBehind && tc <= t_robot + ahead;
    c.blocked = in_window && map.in_collision(q);
    if (in_window && v.norm() > 1e-6 && !c.blocked) {
      const Eigen::Vector2d n(-v.y() / v.norm(), v.x() / v.norm());
      // How far the free interval reaches along ±n, and whether a blocked cell bounds it there.
      bool bound_a = false, bound_b = false;
      const double a = free_extent(map, q, n, params.search_half_width, ds, &bound_a);
      const double b = free_extent(map, q, -n, params.search_half_width, ds, &bound_b);
      // With the line-up, narrow only between two bounds: a path that passes close to one obstacle
      // with open floor on its other side (beside the cylinder at the bridge's ramp foot) is in no
      // corridor, and an entry and staging point fitted there lead the robot astray (the bridge,
      // law unmodified, 2026-12-22: 9 of 13 starts crossed with this, 5 of 13 without). The
      // heading hold keeps the one-sided reading it was measured with (13 of 13; 12 of 13 with
      // the two-sided one, which starts its alignment later beside that cylinder).
      c.narrow = (!line_up || (bound_a && bound_b)) && a + b < params.width;
      if (c.narrow) {
        c.centre = q + 0.5 * (a - b) * n;
        // The free interval is biased where one side is an unseen drop (blocked cell by cell) and
        // the other a seen step (blocked by the inflation disc): by up to a cell, more than a
        // plank's ±0.045 m margin. The middle of the walkable surface itself, when it is bounded
        // by steps or unseen cells on both sides and narrow, is the better centre line.
        Eigen::Vector2d s;
        if (surface_centre(params, elevation, q, n, &s)) {  // even over a cell the map blocks: a gap in the sweeps
          c.centre = s;
          c.surface = true;
        }
      }
    }
    out.push_back(c);
    if (tc >= end) break;
  }
  if (line_up) mark_entries(params, map, &out);
  return out;
}

double narrow_prescribed_time(const PtTimeBound& bound, double r0, double min_time, double speed) {
  const double T_rule = feasible_prescribed_time(r0, bound.v_max, bound.k_r, bound.m, min_time);
  return T_rule < 0.0 ? T_rule : std::max(T_rule, (1.0 + bound.m) * r0 / speed);
}

namespace {

// A narrow-terrain target at `target` for a robot at p, set at t, timed by narrow_prescribed_time().
// Nothing when the bound is infeasible.
std::optional<NavTarget> timed_target(const PtTimeBound& bound, const Eigen::Vector2d& p, const Eigen::Vector2d& target,
                                      double min_time, double speed, double t) {
  const double T = narrow_prescribed_time(bound, (target - p).norm(), min_time, speed);
  if (T < 0.0) return std::nullopt;
  NavTarget n;
  n.valid = true;
  n.target_W = target;
  n.T = T;
  n.t0 = t;
  n.narrow = true;
  return n;
}

}  // namespace

bool narrow_target(const NarrowTerrainParams& params, const PtTimeBound& bound, const std::vector<CorridorSample>& c,
                   const Trajectory& tr, double t, const Eigen::Vector2d& p, NavTarget* out) {
  if (!params.enabled || c.empty()) return false;
  // The sample nearest the robot within ±5 s of the trajectory's clock.
  const double clock = tr.clock(t);
  std::size_t k0 = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (std::abs(c[k].t - clock) > 5.0) continue;
    const double d = (c[k].centre - p).squaredNorm();
    if (d < best) {
      best = d;
      k0 = k;
    }
  }
  if (!std::isfinite(best)) return false;
  bool any = false;
  std::size_t k = k0;
  double along = 0.0;
  const double look_ahead = params.heading_hold ? params.hold_look_ahead : params.look_ahead;
  // Walk on along the centre line; on narrow terrain never past a point that the map now shows
  // in collision (the plan leaving a ramp over a drop just seen): wait short of it for the replan.
  for (; k + 1 < c.size() && along < look_ahead; ++k) {
    any = any || c[k].narrow;
    if (any && c[k + 1].blocked) break;
    along += (c[k + 1].centre - c[k].centre).norm();
  }
  any = any || c[k].narrow;
  const bool walked_full = along >= look_ahead;  // not stopped short by a blocked point or the record's end
  // Line-up (the law unmodified): narrow terrain that starts within line_up_range ahead while the
  // robot is off the extension of its centre line: the staging point first, then the entry.
  if (!params.heading_hold && params.line_up > 0.0 && !c[k0].narrow) {
    double ahead = 0.0;
    for (std::size_t j = k0 + 1; j < c.size() && ahead < params.line_up_range; ++j) {
      ahead += (c[j].centre - c[j - 1].centre).norm();
      if (c[j].blocked) break;
      if (!c[j].narrow) continue;
      if (!c[j].entry) break;
      const Eigen::Vector2d axis = c[j].entry_axis, normal(-axis.y(), axis.x());
      const double s = axis.dot(p - c[j].entry_point), y = normal.dot(p - c[j].entry_point);
      if (s > -kLineUpAtEntry) break;  // at the entry already (or past it): the rule below
      // Off the line: the staging point; on it: the entry. The caller aims it (the point between the
      // two from which the law reaches the entry along the axis) and holds it to arrival or T.
      const Eigen::Vector2d target = std::abs(y) > params.line_up_tolerance ? c[j].stage : c[j].entry_point;
      if ((target - p).norm() < 1e-3) break;
      std::optional<NavTarget> n = timed_target(bound, p, target, bound.min_time, params.line_up_speed, t);
      if (!n) return false;
      n->line_up = true;
      n->entry_W = c[j].entry_point;
      n->stage_W = c[j].stage;
      n->heading = std::atan2(axis.y(), axis.x());
      *out = *n;
      return true;
    }
  }
  // Approach: narrow terrain within kNarrowApproach past the target. The robot lines up with the
  // corridor's centre line and heading before it gets there (entering a ramp diagonally near its
  // low end, where its sides are no steps yet, leaves it off-centre and turning on the slope).
  bool approach = false;
  if (!any) {
    double ahead = 0.0;
    for (std::size_t j = k + 1; j < c.size() && ahead < kNarrowApproach; ++j) {
      ahead += (c[j].centre - c[j - 1].centre).norm();
      if (c[j].blocked) break;
      if (c[j].narrow) {
        approach = true;
        break;
      }
    }
    if (!approach) return false;
  }
  // The centre line near the robot as a straight line fitted (principal axis) to the narrow
  // samples from kNarrowFitMargin behind the robot to kNarrowFitMargin past the target: one
  // sample's centre is off by a cell where the sweeps left a gap, and a heading taken between two
  // samples 0.35 m apart turns the robot by 0.3 rad for it, enough to put a foot off a plank.
  Eigen::Vector2d target = c[k].centre, axis = c[k].centre - c[k0].centre;
  bool fitted = false;
  {
    std::vector<Eigen::Vector2d> pts;
    double back = 0.0;
    std::size_t j0 = k0;
    while (j0 > 0 && back < kNarrowFitMargin) {
      back += (c[j0].centre - c[j0 - 1].centre).norm();
      --j0;
    }
    double fwd = 0.0;
    for (std::size_t j = j0; j < c.size(); ++j) {
      if (j > k) {
        fwd += (c[j].centre - c[j - 1].centre).norm();
        if (fwd > (approach ? kNarrowApproach + kNarrowFitMargin : kNarrowFitMargin)) break;
      }
      if (c[j].narrow) pts.push_back(c[j].centre);
    }
    Eigen::Vector2d mean, d;
    if (principal_axis(pts, 0.05, &mean, &d)) {
      Eigen::Vector2d ref = c[k].centre - c[k0].centre;
      if (ref.norm() < 0.05) ref = tr.velocity(c[k].t);
      axis = d.dot(ref) < 0.0 ? Eigen::Vector2d(-d) : d;
      target = mean + axis * axis.dot(c[k].centre - mean);
      fitted = true;
      // A robot beside the plan stays nearest to an earlier sample than the one it is level with
      // (bridge, 2026-12-25: 0.2 m beside a new plan at the ramp's foot, its nearest sample the
      // plan's first, the target reached and re-set 2.5 cm ahead until the next plan, 2.5 s): walk
      // on until the target lies look_ahead ahead of the robot along the axis, unless a blocked
      // point or the record's end stops the walk.
      if (walked_full && axis.dot(target - p) < kNarrowBehindFraction * look_ahead) {
        std::size_t k2 = k;
        double extra = 0.0;
        const double need = look_ahead - axis.dot(target - p);
        while (need > 0.01 && extra < need && k2 + 1 < c.size() && !c[k2 + 1].blocked) {
          extra += (c[k2 + 1].centre - c[k2].centre).norm();
          ++k2;
        }
        if (k2 != k) {
          k = k2;
          target = mean + axis * axis.dot(c[k].centre - mean);
        }
      }
    }
  }
  if (approach && !fitted) return false;
  const bool final = k + 1 == c.size();
  // Steering (narrow_steers): the target look_ahead from the robot (no further than the walk got:
  // short of a blocked point it waits there) in the axis direction turned towards the centre line
  // by atan(steer_gain * y), so that the law's bearing delta reflects the lateral offset y and, at
  // r ~ sqrt(alpha), the allocation (6) corrects it mostly by turning. Not for the trajectory's
  // end, which the law must reach.
  if (fitted && !final && narrow_steers(params)) {
    const Eigen::Vector2d normal(-axis.y(), axis.x());
    const double y = normal.dot(p - target);  // signed offset of the robot from the fitted centre line
    const double turn = std::clamp(-std::atan(params.steer_gain * y), -params.steer_max, params.steer_max);
    const double dist = std::min(params.look_ahead, (target - p).norm());
    const double base = std::atan2(axis.y(), axis.x());
    target = p + dist * Eigen::Vector2d(std::cos(base + turn), std::sin(base + turn));
  }
  std::optional<NavTarget> n =
      timed_target(bound, p, target, std::max(bound.min_time, c[k].t - c[k0].t), params.speed, t);
  if (!n) return false;
  n->final = final;
  Eigen::Vector2d dir = axis;
  if (dir.norm() < 0.05) dir = tr.velocity(c[k].t);
  if (dir.norm() > 1e-6) {
    n->has_heading = params.heading_hold;
    n->heading = std::atan2(dir.y(), dir.x());
  }
  *out = *n;
  return true;
}

}  // namespace ptnav
