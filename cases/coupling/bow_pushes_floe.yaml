# The ship-ice exchange in one picture: a Wigley hull (10 m, beam 1 m, draft 0.625 m) at a
# prescribed 1 m/s (0.5 s ramp) strikes a floating floe 2 m x 2 m x 0.5 m (128 points, 1,800 kg).
# The floe feels the hull's contact force (eq 23), the hull the equal and opposite ice load
# (eq 24); the water drags the floe. The sharp stem splits the floe at its first strike (at
# 0.66 s, 18 ms: 16 % of the bonds break, and the load stops growing at 67 kN), which sends it
# off at only 0.36 m/s; the bow then slides between the halves rather than pushing them. At 3 s
# the floe holds 603 kg m/s (0.34 m/s): the hull's 815 N s less the water's 211 N s. With
# material.failure: none the strike is elastic (174 kN, 34 ms) and the floe leaves at 1.97 m/s,
# about twice the bow's speed. Checked by tests/app/test_coupled_case.cpp.
#
#   ./build/periship run cases/coupling/bow_pushes_floe.yaml --out out/bow_pushes_floe
#   /usr/bin/python3 tools/plot_coupling.py out/bow_pushes_floe
name: bow_pushes_floe
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: both
bodies:
  - name: floe
    shape: box
    min: [5.3 m, -1 m, -0.43902 m]   # floating at its draft 0.5 x 900 / 1025
    max: [7.3 m, 1 m, 0.06098 m]
    spacing: 0.25 m
water:
  level: 0 m
ship:
  hull: {kind: wigley, length: 10 m}
  mode: prescribed_speed
  speed: 1 m/s
  ramp_time: 0.5 s
solver:
  method: verlet
  end_time: 3 s
output:
  history_every: 50
  snapshots: 4
