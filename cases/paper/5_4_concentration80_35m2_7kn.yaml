# Paper section 5.4: 7 kn, concentration 0.8, mean floe 35 m^2.
# The paper: peaks fluctuate with floe size at fixed concentration (Figs 25, 26).
# Same set-up as 5_1 (see its header and docs/paper-cases.md): full-scale container bow,
# 50 m x 40 m channel, ice 0.5 m, dx = 0.25 m; the bow's waterline tip starts 1 m before the field
# and travels its 50 m (13.9 s at 7 kn).
#
#   ./build/periship run cases/paper/5_4_concentration80_35m2_7kn.yaml --out out/5_4_concentration80_35m2_7kn
#   /usr/bin/python3 tools/plot_coupling.py out/5_4_concentration80_35m2_7kn
name: paper_5_4_concentration80_35m2_7kn
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 0 m, y_min: -20 m, length: 50 m, width: 40 m}
    thickness: 0.5 m
    concentration: 0.8
    mean_floe_area: 35 m^2
    seed: 1
water:
  level: 0 m
  density: 1025 kg/m^3
ship:
  hull: {kind: container_bow, length: 230 m, triangle_size: 1 m}
  mode: prescribed_speed
  speed: 7 kn
  start_x: -116 m
contact:
  load_threshold: 100 kN        # ice-load events: up-crossings of 1e5 N, as the paper counts (5.3)
solver:
  method: verlet
  end_time: 13.9 s
output:
  history_every: 200
  snapshots: 8
