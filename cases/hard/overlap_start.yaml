# Hard case: The bow starts 1 m deep inside the field, through floes: the overlap must be resolved gently
# (hull contact force capped one contact radius inside the hull, coupling/hull_contact.hpp),
# not by an explosion.
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/overlap_start.yaml --out out/hard_overlap_start
name: hard_overlap_start
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 4.0 m, y_min: -4 m, length: 8 m, width: 8 m}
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
  end_time: 0.6 s
output:
  history_every: 50
  snapshots: 2
