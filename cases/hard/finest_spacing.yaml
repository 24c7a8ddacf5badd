# Hard case: The finest spacing of the accuracy study (docs/accuracy-cost.md), dx = 0.125 m (4 layers),
# on a small field.
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/finest_spacing.yaml --out out/hard_finest_spacing
name: hard_finest_spacing
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.125 m
    channel: {x_min: 4.6 m, y_min: -2 m, length: 3 m, width: 4 m}
    thickness: 0.5 m
    concentration: 0.6
    mean_floe_area: 3 m^2
    seed: 3
water:
  level: 0 m
ship:
  hull: {kind: wigley, length: 10 m}
  mode: prescribed_speed
  speed: 1.5 m/s
  ramp_time: 0.3 s
solver:
  method: verlet
  end_time: 0.3 s
output:
  history_every: 50
  snapshots: 2
