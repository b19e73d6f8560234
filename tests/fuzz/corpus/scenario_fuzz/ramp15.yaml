# A 15 degree ramp up to a 0.4 m platform and down again (tests/physics/simulation_test.cpp).
# Rise 0.4 over a run of 0.4 / tan(15 deg) = 1.4928 m.
name: ramp15
bounds: {min: [-5, -5], max: [10, 5]}
robot: {start: [-1.0, 0.0, 0.0]}
terrain:
  - ramp: {start: [0.0, 0.0], end: [1.4928, 0.0], width: 1.5, height: 0.4}
  - plank: {start: [1.4928, 0.0], end: [2.4928, 0.0], width: 1.5, height: 0.4}
  - ramp: {start: [3.9856, 0.0], end: [2.4928, 0.0], width: 1.5, height: 0.4}
