name: t
solver:
	steps: 1
