# Three-point bending test of the paper's section 3 (Fig 5-7; Ji et al. 2011): beam
# 75 x 75 x 700 mm, 5 mm spacing (15 x 15 x 140 points), simply supported on two lines of
# bottom points 600 mm apart, at x = 52.5 and 652.5 mm (the paper does not give the span; we
# take about 50 mm overhangs), loaded at mid-span by a top loader of three point layers
# moving down at 0.02 m/s. Each support is a single line of points across the width: two
# neighbouring lines held in z would form a short clamp that carries a restraining moment
# and lowers the mid-span moment (README, "Bending").
# Both critical stretches are active. Figure: bending strength sigma_f = 3 P L0 / (2 b h^2)
# (eq 11), target 1.125 MPa = E * s0t.
#   periship run cases/calibration/bending.yaml --out out/bending
#   /usr/bin/python3 tools/plot_load_curve.py out/bending
name: bending
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  critical_stretch_compression: 0.003133
  critical_stretch_tension: 0.000625
  failure: both
bodies:
  - name: beam
    shape: box
    min: [0 mm, 0 mm, 0 mm]
    max: [700 mm, 75 mm, 75 mm]
    spacing: 5 mm
regions:
  # A pin (x, y, z held) and a roller (z held), each one line of bottom points (the points
  # at x = 52.5 and 652.5 mm, z = 2.5 mm).
  - name: pin
    min: [50 mm, 0 mm, 0 mm]
    max: [55 mm, 75 mm, 5 mm]
  - name: roller
    min: [650 mm, 0 mm, 0 mm]
    max: [655 mm, 75 mm, 5 mm]
  - name: loader
    min: [345 mm, 0 mm, 60 mm]
    max: [355 mm, 75 mm, 75 mm]
conditions:
  - region: pin
    kind: fixed
  - region: roller
    kind: fixed
    components: z
  - region: loader
    kind: velocity
    components: z                  # x, y free: a loader held in x would add arching action
    velocity: [0, 0, -0.02 m/s]
    ramp_time: 2 ms
solver:
  method: verlet
  safety_factor: 0.8
  end_time: 60 ms
  stop_after_drop: 0.3
output:
  history_every: 20
  snapshots: 6
analysis:
  kind: bending
  region: loader
  axis: z
  span: 600 mm
  width: 75 mm
  height: 75 mm
