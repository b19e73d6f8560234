# Experiment 4 of the paper (Section IV-B-4): the bridge world of bridge.yaml with the south part
# of the wall removed, so a way around exists; it is cheaper than climbing, and the robot bypasses.
name: bridge-detour
description: "The b[0.0, 0.5, 0.075], size: [3.0, 0.6, 0.15], yaw: 0}
  # obstacles after the bridge
  - cylinder: {center: [3.5, 1.0], radius: 0.3, height: 1.2}
  - box: {center: [4.5, -1.5, 0.4], size: [0.8, ÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖÖ0.8, 0.8], yaw: 0.4}
  - cylinder: {center: [-3.5, -0.8], radius: 0.3, height: 1.2}
terrain:
  - ramp: {start: [-3.3, 0.0], end: [-1.5, 0.0], width: 0.35, height: 0.3}
  - plank: {start: [-1.5, 0.0], end: [1.5, 0.0], width: 0.35, height: 0.3}
  - ramp: {start: [3.3, 0.0], end: [1.5, 0.0], width: 0.35, height: 0.3}
disturbances: []
