name: missing-mesh
bounds: {min: [-5, -5], max: [5, 5]}
robot: {start: [0.0, 0.0, 0.0]}
obstacles:
  - box: {center: [3.0, 0.0, 0.5], size: [1, 1, 1], yaw: 0}
  - mesh: {file: no_such_mesh.obj, position: [2.0, 0.0, 0.0], yaw: 0, scale: 1}
