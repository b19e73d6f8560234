# Experiment 3 of the paper (Section IV-B-3): a single-plank bridge with up and down slopes and
# obstacles. A wall across the hall at x = 0 has one gap; the gap is filled with rubble (low boxes,
# 0.15 m, too high a step to walk on) except for the plank, so every feasible path crosses it:
# up the west ramp, along the 0.35 m plank 0.3 m high, down the east ramp.
name: bridge
description: "Single-plank bridge with slopes; every feasible path crosses it (paper Sec. IV-B-3)"
bounds: {min: [-8, -6], max: [8, 6]}
robot: {start: [-6.0, -2.0, 0.0]}
goals: [[6.0, 2.0]]
obstacles:
  # the wall across the hall, with a 1.6 m gap at y in [-0.8, 0.8]
  - box: {center: [0.0, -3.4, 0.5], size: [3.0, 5.2, 1.0], yaw: 0}
  - box: {center: [0.0, 3.4, 0.5], size: [3.0, 5.2, 1.0], yaw: 0}
  # rubble in the gap beside the plank
  - box: {center: [0.0, -0.5, 0.075], size: [3.0, 0.6, 0.15], yaw: 0}
  - box: {center: [0.0, 0.5, 0.075], size: [3.0, 0.6, 0.15], yaw: 0}
  # obstacles after the bridge
  - cylinder: {center: [3.5, 1.0], radius: 0.3, height: 1.2}
  - box: {center: [4.5, -1.5, 0.4], size: [0.8, 0.8, 0.8], yaw: 0.4}
  - cylinder: {center: [-3.5, -0.8], radius: 0.3, height: 1.2}
terrain:
  - ramp: {start: [-3.3, 0.0], end: [-1.5, 0.0], width: 0.35, height: 0.3}
  - plank: {start: [-1.5, 0.0], end: [1.5, 0.0], width: 0.35, height: 0.3}
  - ramp: {start: [3.3, 0.0], end: [1.5, 0.0], width: 0.35, height: 0.3}
disturbances: []
