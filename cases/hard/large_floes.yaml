# Hard case: 40 m^2 floes, the largest of the paper's section 5.4, in 0.8 concentration at 7 kn.
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/large_floes.yaml --out out/hard_large_floes
name: hard_large_floes
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 5.0 m, y_min: -4 m, length: 16 m, width: 8 m}
    thickness: 0.5 m
    concentration: 0.8
    mean_floe_area: 40 m^2
    seed: 3
water:
  level: 0 m
ship:
  hull: {kind: wigley, length: 10 m}
  mode: prescribed_speed
  speed: 7 kn
  ramp_time: 0.3 s
solver:
  method: verlet
  end_time: 0.5 s
output:
  history_every: 50
  snapshots: 2
