# A short open course for the live-A1 tests: one goal 1.5 m ahead and one box beside the way
# (the robot's odometry is aligned to the start pose below).
name: a1-short
description: "Live-A1 loopback test: one goal 1.5 m ahead of a start at (0.5, -0.5) heading 0.3 rad"
bounds: {min: [-2, -3], max: [4, 3]}
robot: {start: [0.5, -0.5, 0.3]}
goals: [[2.0, -0.2]]
obstacles:
  - box: {center: [1.3, 0.8, 0.3], size: [0.4, 0.4, 0.6], yaw: 0}
terrain: []
