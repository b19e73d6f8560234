# Experiment 2 of the paper (Section IV-B-2): the indoor hall of indoor.yaml with pushes on the trunk
# on the way to the first goal. Sized so that a real A1 (12 kg) survives them: lateral and
# longitudinal kicks of 10 N·s (about 0.8 m/s of trunk velocity change, the issue-4 test kick) and
# drags of 20 N sideways and 30 N backwards for 1 s. (A 30 N sideways drag for 1.5 s made the
# simulated A1 fall while walking at 0.5 m/s: measured, so the lateral one is 20 N.) They all fall in the first
# 17 s, while the robot is in the open south-west room (x < 0). The planner keeps the robot near the
# south wall (the route passes the hallway wall at x = 3 through the gap at y < -8), so the lateral
# pushes point north, into the room: a recovered robot has room and the run judges recovery.
name: disturbances
description: "The indoor hall with kicks and drags on the way to the first goal (paper Sec. IV-B-2)"
bounds: {min: [-10, -10], max: [10, 10]}
robot: {start: [-8.0, -8.0, 0.0]}
goals: [[8.0, -8.0]]  # the first goal of indoor only: the experiment is the recovery on the way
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
disturbances:
  - kick: {time: 4.0, impulse: [0, 10, 0]}
  - kick: {time: 8.0, impulse: [-10, 0, 0]}
  - drag: {start: 11.0, end: 12.0, force: [0, 20, 0]}
  - kick: {time: 14.0, impulse: [10, 10, 0]}
  - drag: {start: 16.0, end: 17.0, force: [-30, 0, 0]}
