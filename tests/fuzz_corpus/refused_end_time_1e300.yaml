bodies:
  - {shape: box, min: [0, 0, 0], max: [1, 1, 1], spacing: 0.25}
solver: {end_time: 1e300 s}
