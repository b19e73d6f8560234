# Experiment 5 of the paper (Section IV-B-5): grassland. Trees (cylinder trunks and low-poly tree
# meshes), boulders (meshes), a band of rough ground and a field of furrows. The rough band
# (x in [-4.5, -1]) and the furrows (x in [1.5, 5.1]) span the whole width, so every path from the
# west start to the east goals crosses both. Each furrow is a triangular ridge made of two ramps
# meeting at the crest: 0.8 m base, 0.07 m high (a slope of about 10°, an easy step for an A1
# with 0.08 m foot clearance). Meshes: assets/meshes/{tree,rock}.obj (make_meshes.py).
name: grassland
description: "Trees, rough ground and furrows to traverse (paper Sec. IV-B-5)"
bounds: {min: [-10, -8], max: [10, 8]}
robot: {start: [-8.0, -5.0, 0.0]}
goals: [[7.5, 4.0], [7.5, -5.0]]
obstacles:
  # trees (trunks)
  - cylinder: {center: [-6.0, -2.5], radius: 0.25, height: 3.0}
  - cylinder: {center: [-5.5, 2.0], radius: 0.3, height: 3.0}
  - cylinder: {center: [-3.0, -5.5], radius: 0.2, height: 3.0}
  - cylinder: {center: [-2.5, 0.5], radius: 0.3, height: 3.0}
  - cylinder: {center: [-0.5, -3.0], radius: 0.25, height: 3.0}
  - cylinder: {center: [0.5, 4.0], radius: 0.3, height: 3.0}
  - cylinder: {center: [3.0, -1.5], radius: 0.2, height: 3.0}
  - cylinder: {center: [5.5, 1.5], radius: 0.25, height: 3.0}
  - cylinder: {center: [6.0, -2.5], radius: 0.3, height: 3.0}
  # trees and boulders as meshes
  - mesh: {file: assets/meshes/tree.obj, position: [-7.0, 4.5, 0.0], yaw: 0.0, scale: 1.0}
  - mesh: {file: assets/meshes/tree.obj, position: [1.0, -5.5, 0.0], yaw: 0.4, scale: 1.2}
  - mesh: {file: assets/meshes/tree.obj, position: [8.5, 0.5, 0.0], yaw: 1.0, scale: 0.9}
  - mesh: {file: assets/meshes/rock.obj, position: [-4.0, -1.5, 0.0], yaw: 0.3, scale: 1.0}
  - mesh: {file: assets/meshes/rock.obj, position: [4.0, 3.5, 0.0], yaw: -0.7, scale: 1.2}
terrain:
  # rough ground band, full width
  - rough: {min: [-4.5, -8.0], max: [-1.0, 8.0], amplitude: 0.03, wavelength: 0.8, seed: 11}
  # furrows: three ridges across the field, crests at x = 1.9, 3.1, 4.3
  - ramp: {start: [1.5, 0.0], end: [1.9, 0.0], width: 16.0, height: 0.07}
  - ramp: {start: [2.3, 0.0], end: [1.9, 0.0], width: 16.0, height: 0.07}
  - ramp: {start: [2.7, 0.0], end: [3.1, 0.0], width: 16.0, height: 0.07}
  - ramp: {start: [3.5, 0.0], end: [3.1, 0.0], width: 16.0, height: 0.07}
  - ramp: {start: [3.9, 0.0], end: [4.3, 0.0], width: 16.0, height: 0.07}
  - ramp: {start: [4.7, 0.0], end: [4.3, 0.0], width: 16.0, height: 0.07}
  # a patch of rougher ground between the furrows and the goals
  - rough: {min: [5.5, -8.0], max: [8.0, -3.0], amplitude: 0.025, wavelength: 0.6, seed: 12}
disturbances: []
