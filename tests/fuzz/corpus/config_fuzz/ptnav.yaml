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
# The high-level planner plans at half the law's speed limit: the PT law (7) with m = 1 peaks at
# twice its average speed (core/DESIGN.md D3), so a trajectory at v_max / 2 is one the law can
# follow on schedule. Limits on the norm, as the kinodynamic A* (core/planning/planning_limits.hpp).
planner:
  limits: {v_max: 0.5, a_max: 0.5}
  optimizer: {max_vel: 0.5, max_acc: 0.5, per_axis_limits: false}
# The PT law front-loads each local target (r(t) = r0·exp(-c·Phi(t)): 87 % of the way after half
# of T), so the robot runs up to ~0.4 r0 ahead of the trajectory's clock by design; the 0.3 m
# deviation trigger of core/DESIGN.md D7 would then replan on every target.
local_target: {max_deviation: 0.6}
