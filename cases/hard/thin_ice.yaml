# Hard case: Single-layer thin ice: dx = h = 0.25 m, one point through the thickness.
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/thin_ice.yaml --out out/hard_thin_ice
name: hard_thin_ice
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 5.0 m, y_min: -4 m, length: 8 m, width: 8 m}
    thickness: 0.25 m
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
  end_time: 0.6 s
output:
  history_every: 50
  snapshots: 2
