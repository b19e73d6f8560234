name: a
terrain:
  - rough: {min: [0, 0], max: [1, 1], amplitude: 1e30, wavelength: 0.5}
