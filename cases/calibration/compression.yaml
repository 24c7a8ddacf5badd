# Uniaxial compression test of the paper's section 3 (Fig 2-4; Wang et al. 2014 Bohai ice):
# specimen 70 x 70 x 175 mm of 14 x 14 x 35 points (dx = 5 mm) between two loaders of three
# point layers each; the top loader moves down at 0.02 m/s, the bottom one is held.
# Bonds break by the compressive critical stretch alone, as in the paper. Figure: strength
# sigma_c = F_max / a^2 (eq 10), target 5.6 MPa = E * s0c.
#   periship run cases/calibration/compression.yaml --out out/compression
#   /usr/bin/python3 tools/plot_load_curve.py out/compression
name: compression
material:
  youngs_modulus: 1.8 GPa
  density: 900 kg/m^3
  critical_stretch_compression: 0.003133
  critical_stretch_tension: 0.000625
  failure: compression_only        # both: lateral bonds also break in tension (see README)
discretisation:
  horizon_factor: 3.015
  partial_volume: true
  surface_correction: true
bodies:
  - name: specimen_and_loaders
    shape: box
    min: [0 mm, 0 mm, -15 mm]
    max: [70 mm, 70 mm, 190 mm]
    spacing: 5 mm
regions:
  - name: base
    min: [0 mm, 0 mm, -15 mm]
    max: [70 mm, 70 mm, 0 mm]
  - name: indenter
    min: [0 mm, 0 mm, 175 mm]
    max: [70 mm, 70 mm, 190 mm]
conditions:
  - region: base
    kind: fixed
  - region: indenter
    kind: velocity
    velocity: [0, 0, -0.02 m/s]
    ramp_time: 2 ms                # a smooth start: a jump in velocity sends a stress wave
solver:
  method: verlet
  safety_factor: 0.8
  end_time: 60 ms
  stop_after_drop: 0.5             # the peak is past once the load has halved
output:
  history_every: 20
  snapshots: 6
analysis:
  kind: compression
  region: indenter
  axis: z
  area: 4900 mm^2
  gauge_length: 175 mm
