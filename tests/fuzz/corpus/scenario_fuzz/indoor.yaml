# Experiment 1 of the paper (Section IV-B-1): a cluttered indoor hall with hallways.
# Two long inner walls make an S-shaped route; boxes and pillars clutter the rooms. The robot
# starts in the south-west corner and visits the four corners in sequence.
name: indoor
description: "Cluttered hall with hallways; four goals at its corners, in sequence (paper Sec. IV-B-1)"
bounds: {min: [-10, -10], max: [10, 10]}
robot: {start: [-8.0, -8.0, 0.0]}
goals: [[8.0, -8.0], [8.0, 8.0], [-8.0, 8.0], [-8.0, -8.0]]
obstacles:
  # outer walls
  - box: {center: [0.0, -9.9, 0.5], size: [20.0, 0.2, 1.0], yaw: 0}
  - box: {center: [0.0, 9.9, 0.5], size: [20.0, 0.2, 1.0], yaw: 0}
  - box: {center: [-9.9, 0.0, 0.5], size: [0.2, 20.0, 1.0], yaw: 0}
  - box: {center: [9.9, 0.0, 0.5], size: [0.2, 20.0, 1.0], yaw: 0}
  # hallway walls
  - box: {center: [-3.0, 2.5, 0.5], size: [0.3, 11.0, 1.0], yaw: 0}
  - box: {center: [3.0, -2.5, 0.5], size: [0.3, 11.0, 1.0], yaw: 0}
  # clutter
  - box: {center: [-6.5, -4.0, 0.4], size: [1.2, 0.8, 0.8], yaw: 0.3}
  - box: {center: [-6.0, 3.0, 0.4], size: [1.0, 1.0, 0.8], yaw: -0.4}
  - box: {center: [0.0, 5.0, 0.4], size: [1.5, 0.6, 0.8], yaw: 0.8}
  - box: {center: [0.5, -6.5, 0.4], size: [0.8, 1.6, 0.8], yaw: 0.0}
  - box: {center: [6.5, 2.0, 0.4], size: [1.0, 1.4, 0.8], yaw: 0.5}
  - cylinder: {center: [-7.5, 0.0], radius: 0.3, height: 1.5}
  - cylinder: {center: [-1.0, -2.0], radius: 0.35, height: 1.5}
  - cylinder: {center: [1.0, 1.0], radius: 0.3, height: 1.5}
  - cylinder: {center: [6.0, -5.5], radius: 0.4, height: 1.5}
  - cylinder: {center: [5.5, 6.5], radius: 0.3, height: 1.5}
  - cylinder: {center: [-5.0, 7.0], radius: 0.35, height: 1.5}
terrain: []
disturbances: []
