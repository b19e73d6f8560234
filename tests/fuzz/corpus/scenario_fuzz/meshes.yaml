# Three unit cubes from OBJ, STL and glTF, scaled to 0.6 m, standing on the ground in front of the robot.
name: meshes
bounds: {min: [-5, -5], max: [5, 5]}
robot: {start: [0.0, 0.0, 0.0]}
obstacles:
  - mesh: {file: cube.obj, position: [2.0, 0.0, 0.3], yaw: 0, scale: 0.6}
  - mesh: {file: tests/physics/testdata/cube.stl, position: [0.0, 2.0, 0.3], yaw: 0, scale: 0.6}
  - mesh: {file: cube.gltf, position: [-2.0, 0.0, 0.3], yaw: 0, scale: 0.6}
