# The paper's rubble field (section 4.1, Fig 11): concentration 0.8, mean floe 30 m^2, ice 0.5 m
# thick, dx = 0.25 m (point volume 0.015625 m^3), 51,200 points in the paper. A 50 m x 40 m
# channel holds that ice area (0.8 x 2000 m^2 = 1600 m^2 = 25,600 columns x 2 layers). The floes
# start at their equilibrium draft and float in still water for a tenth of a second.
#
#   ./build/periship run cases/rubble/paper_field.yaml --out out/paper_field
#   /usr/bin/python3 tools/plot_rubble_field.py out/paper_field
name: paper_rubble_field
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
    pattern: random
    seed: 1
water:
  level: 0 m
  density: 1025 kg/m^3
solver:
  method: verlet
  end_time: 0.1 s
output:
  history_every: 50
  snapshots: 2
