bodies:
  - {shape: box, min: [0, 0, 0], max: [1e300, 1, 1], spacing: 1e299}
solver: {steps: 1}
