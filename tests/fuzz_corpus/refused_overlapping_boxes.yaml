bodies:
  - {shape: box, min: [0, 0, 0], max: [1, 1, 1], spacing: 0.25}
  - {shape: box, min: [0.5, 0, 0], max: [1.5, 1, 1], spacing: 0.25}
solver: {steps: 1}
contact: {ice_ice: false}
