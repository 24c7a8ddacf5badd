# Hard case: A thrust step from zero to full: no ramp, the ship (free in surge, 5 % added mass) starts at rest
# against the field's edge.
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/thrust_step.yaml --out out/hard_thrust_step
name: hard_thrust_step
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
    concentration: 0.6
    mean_floe_area: 3 m^2
    seed: 3
water:
  level: 0 m
ship:
  hull: {kind: wigley, length: 10 m}
  mode: thrust
  thrust: 20 kN
  resistance: {kind: ittc1957}
  added_mass_surge: 0.05
solver:
  method: verlet
  end_time: 0.6 s
output:
  history_every: 50
  snapshots: 2
