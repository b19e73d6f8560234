name: a
bounds: {min: [-1e300, -1e300], max: [1e300, 1e300]}
