# A prescribed-speed ship through a small rubble field: a Wigley hull (10 m, beam 1 m) at
# 1.5 m/s (0.3 s ramp) enters a 12 m x 8 m channel at concentration 0.6 (mean floe 3 m^2,
# 0.5 m thick, dx = 0.25 m: about 1,800 points). Floes float, drag, collide with each other and
# with the hull, and break.
#
#   ./build/periship run cases/coupling/rubble_transit.yaml --out out/rubble_transit
#   /usr/bin/python3 tools/plot_coupling.py out/rubble_transit
#   /usr/bin/python3 tools/plot_rubble_field.py out/rubble_transit --last
name: rubble_transit
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 5.3 m, y_min: -4 m, length: 12 m, width: 8 m}
    thickness: 0.5 m
    concentration: 0.6
    mean_floe_area: 3 m^2
    seed: 3
water:
  level: 9223372036854775808 m
ship:
  hull: {kind: wigley, length: 10 m}
  mode: prescribed_speed
  speed: 1.5 m/s
  ramp_time: 0.3 s
solver:
  method: verlet
  end_time: 2 s
output:
  history_every: 50
  snapshots: 3
