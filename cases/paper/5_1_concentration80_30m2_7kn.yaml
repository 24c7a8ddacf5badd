# Paper section 5.1: the container ship's bow at full scale, 7 kn, through a channel covered
# with rubble of concentration 0.8 and mean floe 30 m^2, ice 0.5 m thick, dx = 0.25 m (the
# paper's 51,200 points). The paper reports a peak ice load of 0.858 MN (Fig 16).
#
# Choices the paper leaves open (docs/paper-cases.md): a 50 m x 40 m channel (the area that holds
# 51,200 points at C = 0.8; 40 m is wider than the 32.2 m beam); the bow segment (0.4 Lpp) with
# 1 m triangles; the bow's waterline tip starting 1 m before the field and travelling the field's
# 50 m (14 s at 7 kn); default contact (c_sh = 5c, r_sh = dx/2, no friction), ice-ice contact on,
# water with gravity, buoyancy and drag (the paper has no drag).
#
#   ./build/periship run cases/paper/5_1_concentration80_30m2_7kn.yaml --out out/paper_5_1
#   /usr/bin/python3 tools/plot_coupling.py out/paper_5_1
name: paper_5_1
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
    mean_floe_area: 30 m^2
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
  end_time: 14 s
output:
  history_every: 200
  snapshots: 8
