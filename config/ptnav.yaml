# ptnav parameters. Every key is optional; a missing key keeps its default (the paper's values,
# see core/control/reactive_params.hpp). Unknown keys are errors. `ptnav config show` prints all.
reactive:
  controller: ptc      # ptc: prescribed-time law (7), then (9) after T; clf: the CLF baseline (9)
  pt: {prescribed_time_s: 4.0, k_r: 0.01, k_delta: 0.01, m: 1}
  clf: {k_r1: 1.0, k_r2: 1.0, k_delta1: 1.0, k_delta2: 1.0}
  alpha: 1.0
  control_rate_hz: 500.0
  r_stop: 0.03          # translation stops below this distance [m]
  delta_hysteresis: 0.1 # band near delta = ±pi that keeps the turning side [rad]
  # Lead u + tau u' on the law's output for the body's lag (an addition, core/control/lag_compensation.hpp).
  # 0 for the A1 (sim and live): its response is mostly an acceleration limit, and with targets held
  # to T a 0.1 s lead gave r(T) 0.010 / 0.036 / 0.011 m on indoor / disturbances / grassland against
  # 0.007 / 0.025 / 0.009 m without. The kinematic backend has its own (kinematic.lag_compensation_s).
  lag_compensation_s: 0.0
# The high-level planner plans at half the law's speed limit: the PT law (7) with m = 1 peaks at
# twice its average speed (core/DESIGN.md D3), so a trajectory at v_max / 2 is one the law can
# follow on schedule. Limits on the norm, as the kinodynamic A* (core/planning/planning_limits.hpp).
planner:
  limits: {v_max: 0.5, a_max: 0.5}
  optimizer: {per_axis_limits: false}  # its v/a/j limits are planner.limits
# The PT law front-loads each local target (r(t) = r0·exp(-c·Phi(t)): 87 % of the way after half
# of T), so the robot runs up to ~0.4 r0 ahead of the trajectory's clock by design; the 0.3 m
# deviation trigger of core/DESIGN.md D7 would then replan on every target.
# renew_at_T: true (what this file ships) holds each open-terrain target to t0 + T and renews it
# then (or on a new plan): the law runs every target's whole window, so the report's r(T) is the
# distance left at T of every target not replaced by a replan (issue 14's promise). The price is
# time: the robot keeps the plan's schedule and stands on each target from ~0.7 T (indoor on the
# Bullet A1 201.6 s to its goals against 149.0 s with renew_at_T: false, which renews a target as
# soon as the robot is within reach_radius, before T, so r(T) is observed only for targets still
# short at T). A target held longer than the plan gave it holds the plan's clock back
# (hold_plan_clock, the default: indoor 42 -> 28 replans, 210.5 -> 201.6 s). retime_deviation: a
# target the robot was pushed 0.35 m farther from than the law's own solution gets a new window
# from there (the disturbances run: 3 targets, on a run with 5 kicks and drags; 0 on indoor, grassland
# and the bridges, whose body lag stays under it: 0.25 m retimed 43 indoor targets). Measured on the
# Bullet A1: see README.md, "The arrival promise".
local_target: {max_deviation: 0.6, renew_at_T: true, retime_deviation: 0.35}
