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
