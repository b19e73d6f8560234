# A lateral kick of 10 N s on the trunk at t = 3 s.
name: kick
bounds: {min: [-5, -5], max: [15, 5]}
robot: {start: [0.0, 0.0, 0.0]}
disturbances:
  - kick: {time: 3.0, impulse: [0.0, 10.0, 0.0]}
