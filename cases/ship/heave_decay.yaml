# Free heave of the Wigley hull (L 1 m, B 0.1 m, T 0.0625 m), all six degrees of freedom,
# hydrostatics from the hull clipped at the waterline every step, no thrust and no damping:
# released 1 mm above its floating position it oscillates with the natural period
# 2 pi sqrt(m / (rho g A_wp)) = 0.409 s (A_wp = 2/3 L B in closed form; summary.json:
# heave_natural_period_s from the mesh), about the draft where rho V = m.
#
#   ./build/periship run cases/ship/heave_decay.yaml --out out/heave_decay
name: heave_decay
description: Wigley hull released above its floating position, free in six degrees of freedom
ship:
  hull:
    kind: wigley
    length: 1 m
    triangle_size: 10 mm
  mode: thrust
  thrust: 0 N
  resistance: {kind: quadratic, speed: 1 m/s, force: 1 N}
  dofs: all
  initial_heave: 1 mm
  kg: 35 mm                       # below the metacentre: KM = 5/8 T + 9 B^2/(105 T) = 53 mm
  gyration_radii: [40 mm, 250 mm, 250 mm]
solver:
  time_step: 1 ms
  end_time: 4.1 s                 # ten periods
output:
  history_every: 1
