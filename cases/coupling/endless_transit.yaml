# A field that never ends: a 4 m Wigley hull at 2 m/s through a 10 m channel of rubble
# (concentration 0.6, mean floe 1 m^2, 0.25 m ice, one layer of points at dx = 0.25 m) whose
# floes come back in ahead once they are 0.5 m aft of the hull (bodies[0].recycle_behind). The
# bow sails 16 m, past the channel's end at 12.1 m: from there on it meets recycled floes.
# Checked by tests/run/test_endless_field.cpp.
#
#   ./build/periship run cases/coupling/endless_transit.yaml --out out/endless_transit
#   /usr/bin/python3 tools/plot_coupling.py out/endless_transit
name: endless_transit
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 2.1 m, y_min: -1.5 m, length: 16 m, width: 3 m}
    thickness: 0.25 m
    concentration: 0.6
    mean_floe_area: 1 m^2
    seed: 3
    recycle_behind: 0.5 m
water:
  level: 0 m
ship:
  hull: {kind: wigley, length: 4 m}
  mode: prescribed_speed
  speed: 2 m/s
  ramp_time: 0.3 s
solver:
  method: verlet
  end_time: 12 s
output:
  history_every: 50
  snapshots: 4
