# Open water, speed against thrust: the paper's container ship model (Table 1: Lpp 4.3671 m,
# B 0.6114 m, T 0.2051 m; our parametric lines, CB 0.65) pushed by a thrust staircase of
# 1, 2, 3, 4 and 5 N (600 s for the first level, from rest, then 300 s each), against the ITTC-1957 friction line with a form factor
# of 0.2 and the hull's wetted area. The ship settles at each level where T = R(V)
# (summary.json: final_speed_m_per_s against target_speed_m_per_s). Surge only, 5 % surge
# added mass. For scale: 7 kn at full scale is 0.496 m/s for this model (Froude scaling).
#
#   ./build/periship run cases/ship/open_water.yaml --out out/open_water
#   /usr/bin/python3 tools/plot_open_water.py out/open_water
name: open_water
description: container ship model in open water, thrust staircase against ITTC-1957 resistance
ship:
  hull:
    kind: container
    length: 4.3671 m
    triangle_size: 30 mm
  mode: thrust
  thrust_curve:
    time:  [0, 600 s, 600 s, 900 s, 900 s, 1200 s, 1200 s, 1500 s, 1500 s, 1800 s]
    force: [1 N, 1 N, 2 N, 2 N, 3 N, 3 N, 4 N, 4 N, 5 N, 5 N]
  resistance:
    kind: ittc1957
    form_factor: 0.2
  added_mass_surge: 0.05
  dofs: surge
  water_density: 1000 kg/m^3
solver:
  time_step: 10 ms
  end_time: 1800 s
output:
  history_every: 50
