# Quasi-static cantilever of the paper's section 3 (Fig 10), solved by adaptive dynamic
# relaxation: the bending beam's section, 75 x 75 mm, 700 mm long, 5 mm spacing, clamped by
# three fixed point layers beyond x = 0 and loaded by F = 5 N (downwards) spread over its last
# point layer. Figure: the centre-line deflection against Euler-Bernoulli,
# w(x) = F x^2 (3L - x) / (6 E I), I = b h^3 / 12; max_rel_error away from both ends, where
# "away" leaves out one beam depth plus one horizon (90 mm) at each end: Saint-Venant's end
# zone of the clamp and of the spread load. x runs from the centres of the last held layer
# (x = -2.5 mm) to the centres of the loaded layer (697.5 mm), L = 700 mm: the bonds from free
# points to held points deform over their whole length, so the discrete beam is clamped at the
# held points' centres, not at the region's face (README, "ADR cases"). The beam is stocky
# (L/h = 9.3), so summary.json also gives max_rel_error_timoshenko against the deflection with
# shear (Cowper's kappa).
#   periship run cases/calibration/cantilever_adr.yaml --out out/cantilever
#   /usr/bin/python3 tools/plot_centre_line.py out/cantilever
name: cantilever_adr
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: none
bodies:
  - name: beam
    shape: box
    min: [-15 mm, 0 mm, 0 mm]
    max: [700 mm, 75 mm, 75 mm]
    spacing: 5 mm
regions:
  - name: clamp
    min: [-15 mm, 0 mm, 0 mm]
    max: [0 mm, 75 mm, 75 mm]
  - name: load_layer
    min: [695 mm, 0 mm, 0 mm]
    max: [700 mm, 75 mm, 75 mm]
conditions:
  - region: clamp
    kind: fixed
  - region: load_layer
    kind: body_force
    force: [0, 0, -5 N]
solver:
  method: adr
  adr_tolerance: 1e-6
  adr_max_iterations: 300000
output:
  snapshots: 1
analysis:
  kind: cantilever
  force: -5 N
  width: 75 mm
  height: 75 mm
  deflection_axis: z
  line_start: [-2.5 mm, 37.5 mm, 37.5 mm]   # centres of the last held layer
  line_end: [697.5 mm, 37.5 mm, 37.5 mm]    # centres of the loaded layer
  exclude_ends: 90 mm
