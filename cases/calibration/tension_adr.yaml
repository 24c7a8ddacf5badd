# Quasi-static uniaxial tension of the paper's section 3 (Fig 9), solved by adaptive dynamic
# relaxation: bar 70 x 70 x 175 mm (14 x 14 x 35 points, dx = 5 mm) held by three fixed point
# layers beyond z = 0 and pulled by F = 500 N spread as a body-force density over its last
# point layer. Figure: the centre-line displacement against the elastic bar u = F z / (E A);
# max_rel_error over the bar away from both ends (3 horizons left out at each end). z runs from
# the centres of the last held layer (z = -2.5 mm) to the centres of the loaded layer, as in the
# cantilever (README, "ADR cases"); the clamp also holds the bar's end from contracting sideways,
# which stiffens the first few layers (a Saint-Venant zone of its own), hence 3 horizons.
#   periship run cases/calibration/tension_adr.yaml --out out/tension
#   /usr/bin/python3 tools/plot_centre_line.py out/tension
name: tension_adr
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  failure: none                    # elastic: a 500 N load is far below failure
bodies:
  - name: bar
    shape: box
    min: [0 mm, 0 mm, -15 mm]
    max: [70 mm, 70 mm, 175 mm]
    spacing: 5 mm
regions:
  - name: clamp
    min: [0 mm, 0 mm, -15 mm]
    max: [70 mm, 70 mm, 0 mm]
  - name: load_layer
    min: [0 mm, 0 mm, 170 mm]
    max: [70 mm, 70 mm, 175 mm]
conditions:
  - region: clamp
    kind: fixed
  - region: load_layer
    kind: body_force
    force: [0, 0, 500 N]
solver:
  method: adr
  adr_tolerance: 1e-7
  adr_max_iterations: 200000
output:
  snapshots: 1
analysis:
  kind: bar_tension
  force: 500 N
  area: 4900 mm^2
  line_start: [35 mm, 35 mm, -2.5 mm]   # centres of the last held layer
  line_end: [35 mm, 35 mm, 172.5 mm]    # centres of the loaded layer
  exclude_ends: 45 mm
