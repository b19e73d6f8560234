# The issue's bridge: a 0.35 m wide, 3 m long plank 0.3 m high with ramps at both ends (as in
# config/scenarios/bridge.yaml, without the walls).
name: plank
bounds: {min: [-6, -3], max: [6, 3]}
robot: {start: [-4.2, 0.0, 0.0]}
terrain:
  - ramp: {start: [-3.3, 0.0], end: [-1.5, 0.0], width: 0.35, height: 0.3}
  - plank: {start: [-1.5, 0.0], end: [1.5, 0.0], width: 0.35, height: 0.3}
  - ramp: {start: [3.3, 0.0], end: [1.5, 0.0], width: 0.35, height: 0.3}
