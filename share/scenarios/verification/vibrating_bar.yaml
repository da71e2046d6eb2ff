# Vibrating bar (Bardenhagen 2002): an elastic bar fixed at x = 0 and free at x = L, started in
# its first mode, v(x) = v0 sin(pi x / 2L). A 2-D strip one cell high on rollers. Analytic
# centre-of-mass velocity: (2 v0 / pi) cos(w t), w = (pi / 2L) sqrt(E / rho).
tsuchi: 1
title: vibrating bar, L = 25, E = 100, rho = 1, v0 = 0.1
dimension: 2
scheme: musl
grid:
  origin: [0, 0]
  extent: [30, 1]      # the bar is 25 long; room for the free end to move
  cell_size: 1         # 25 cells along the bar
shape_function: linear
materials:
  - {name: bar, law: linear_elastic, density: 1, youngs_modulus: 100, poisson_ratio: 0}
bodies:
  - name: bar
    material: bar
    particles_per_cell: 2
    box: {min: [0, 0], max: [25, 1]}
    velocity: ["0.1 * sin(pi * x / 50)", 0]
conditions:
  - {name: fixed_end, type: velocity, face: x_min, velocity_x: 0}
  - {name: rollers_bottom, type: velocity, face: y_min, velocity_y: 0}
  - {name: rollers_top, type: velocity, face: y_max, velocity_y: 0}
time:
  duration: 10         # one period, 2 pi / w = 10
  courant: 0.5
output:
  field_interval: 1
  series_interval: 0.05
