# Hard case: Contact stiffness 10x the default, ice-ice and hull (the stable step shrinks with it).
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/stiff_contact.yaml --out out/hard_stiff_contact
name: hard_stiff_contact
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
  mode: prescribed_speed
  speed: 1.5 m/s
  ramp_time: 0.3 s
contact:
  ice_stiffness_factor: 50
  hull_stiffness_factor: 50
solver:
  method: verlet
  end_time: 0.4 s
output:
  history_every: 50
  snapshots: 2
