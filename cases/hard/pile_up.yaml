# Hard case: Floes pushed into a pile against the hull: the far end of a dense field is held fixed (a
# wall of ice), so the floes ahead of the bow have nowhere to go but onto and under each other.
# Checked by tests/hard (ctest -L hard): no NaN, bounded point speeds, energy within the work
# put in, hull penetration under r_sh, finite damage.
#   ./build/periship run cases/hard/pile_up.yaml --out out/hard_pile_up
name: hard_pile_up
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 5.0 m, y_min: -4 m, length: 4 m, width: 8 m}
    thickness: 0.5 m
    concentration: 0.8
    mean_floe_area: 2 m^2
    seed: 3
water:
  level: 0 m
regions:
  - name: wall
    min: [8.3 m, -4 m, -1 m]
    max: [9.1 m, 4 m, 1 m]
conditions:
  - region: wall
    kind: fixed
ship:
  hull: {kind: wigley, length: 10 m}
  mode: prescribed_speed
  speed: 3 m/s
  ramp_time: 0.3 s
solver:
  method: verlet
  end_time: 0.8 s
output:
  history_every: 50
  snapshots: 2
