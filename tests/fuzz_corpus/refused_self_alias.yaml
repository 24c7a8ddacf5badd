name: a
bodies: &b
  - *b
solver: {steps: 1}
