base: &base {shape: box, min: [0,0,0], max: [1,1,1], spacing: 0.25}
bodies:
  - <<: *base
solver: {steps: 1}
