# Steady ice resistance of a whole ship at full scale: the container ship of the paper's
# Table 1 complete, stem to stern with its parallel middle body (Lpp 230 m, B 32.2 m,
# T 10.8 m), at a prescribed 7 kn through rubble of concentration 0.8 (mean floe 30 m^2,
# 0.5 m ice, dx = 0.25 m) in a 40 m channel that never ends: floes 10 m aft of the hull come
# back in ahead, one channel length (280 m) on. The bow starts 1 m before the ice and sails
# three ship lengths (690 m, 192 s); the resistance window starts once the hull is wholly in
# the ice (its origin, midship, at x = 125 m: the aft end 10 m into the channel) and ends with
# the run. Sleeping and rigid floes are on: far from the hull the ice does not deform.
# About 287,000 points; what a run costs is in docs/steady-resistance.md.
#
#   ./build/periship run cases/steady/container_c80_7kn.yaml --out out/steady_c80 --profile
name: steady_container_c80_7kn
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: rubble
    shape: rubble
    spacing: 0.25 m
    channel: {x_min: 0 m, y_min: -20 m, length: 280 m, width: 40 m}
    thickness: 0.5 m
    concentration: 0.8
    mean_floe_area: 30 m^2
    seed: 1
    recycle_behind: 10 m
water:
  level: 0 m
  density: 1025 kg/m^3
contact:
  hull_friction: 0.05       # painted steel on ice, a new hull (docs/free-running.md, "Friction")
  ice_friction: 0.1         # sea ice on sea ice sliding fast
ship:
  hull: {kind: container, length: 230 m, triangle_size: 1 m}
  mode: prescribed_speed
  speed: 7 kn
  start_x: -116 m
analysis:
  kind: resistance
  from_x: 125 m
  to_x: 574 m
sleeping:
  enabled: true
  rigid_touching: true
solver:
  method: verlet
  end_time: 192 s
output:
  history_every: 2000
  snapshots: 6
