# Paper section 5.3: 3 kn, mean floe 30 m^2, concentration 0.4.
# The paper: peak 305,400 N, 13 peaks above 1e5 N (Fig 22).
# Same set-up as 5_1 (see its header and docs/paper-cases.md): full-scale container bow,
# 50 m x 40 m channel, ice 0.5 m, dx = 0.25 m; the bow's waterline tip starts 1 m before the field
# and travels its 50 m (32.4 s at 3 kn).
#
#   ./build/periship run cases/paper/5_3_concentration40_30m2_3kn.yaml --out out/5_3_concentration40_30m2_3kn
#   /usr/bin/python3 tools/plot_coupling.py out/5_3_concentration40_30m2_3kn
name: paper_5_3_concentration40_30m2_3kn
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
    concentration: 0.4
    mean_floe_area: 30 m^2
    seed: 1
water:
  level: 0 m
  density: 1025 kg/m^3
ship:
  hull: {kind: container_bow, length: 230 m, triangle_size: 1 m}
  mode: prescribed_speed
  speed: 3 kn
  start_x: -116 m
contact:
  load_threshold: 100 kN        # ice-load events: up-crossings of 1e5 N, as the paper counts (5.3)
solver:
  method: verlet
  end_time: 32.4 s
output:
  history_every: 200
  snapshots: 8
