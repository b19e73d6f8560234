name: a
obstacles:
  - {[box]: {center: [0, 0, 0]}}
