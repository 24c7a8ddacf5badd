# Hard case: 9 kn in 0.8 concentration: the fastest speed and the densest field of the paper's sweeps, on a
# 10 m Wigley hull whose bow starts at the field's edge.
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/fast_dense.yaml --out out/hard_fast_dense
name: hard_fast_dense
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 5.0 m, y_min: -4 m, length: 8 m, width: 8 m}
    thickness: 0.5 m
    concentration: 0.8
    mean_floe_area: 3 m^2
    seed: 3
water:
  level: 0 m
ship:
  hull: {kind: wigley, length: 10 m}
  mode: prescribed_speed
  speed: 9 kn
  ramp_time: 0.3 s
solver:
  method: verlet
  end_time: 0.5 s
output:
  history_every: 50
  snapshots: 2
