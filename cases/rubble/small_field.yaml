# A small rubble field for a quick look and the tests: 20 m x 16 m, concentration 0.6,
# mean floe 8 m^2, a regular (Lloyd) field with no floe under 2 m^2.
#
#   ./build/periship run cases/rubble/small_field.yaml --out out/small_field
#   /usr/bin/python3 tools/plot_rubble_field.py out/small_field
name: small_rubble_field
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {length: 20 m, width: 16 m}
    thickness: 0.5 m
    concentration: 0.6
    mean_floe_area: 8 m^2
    min_floe_area: 2 m^2
    pattern: lloyd
    lloyd_iterations: 5
    seed: 7
water:
  level: 0 m
solver:
  method: verlet
  end_time: 0.02 s
output:
  history_every: 20
  snapshots: 2
