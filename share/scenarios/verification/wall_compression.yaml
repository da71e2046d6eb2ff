# An elastic block squeezed between two frictionless rigid walls: the left wall is fixed, the
# right one is driven into the block (its speed ramped up over 10 periods, then 5 mm/s). The
# block floats (no gravity, no floor), so the stress is uniaxial in plane strain and the
# quasi-static reaction is F = E / (1 - nu^2) (delta / L) H. The walls' impulses equal the
# block's momentum change step by step. tests/test_rigid_wall.cpp checks both.
tsuchi: 1
title: elastic block compressed by a moving rigid wall
dimension: 2
grid:
  origin: [0, 0]
  extent: [0.32, 0.2]
  cell_size: 0.02
shape_function: linear
materials:
  - {name: block, law: linear_elastic, density: 1000, youngs_modulus: 1.0e6, poisson_ratio: 0.3}
bodies:
  - {name: block, material: block, particles_per_cell: 2, box: {min: [0.04, 0.04], max: [0.24, 0.14]}}
conditions:
  - {name: fixed_wall, type: rigid_wall, corner: [0.04, 0], edge: [0, 0.2], normal: [1, 0]}
  - name: driven_wall
    type: rigid_wall
    corner: [0.24, 0]
    edge: [0, 0.2]
    normal: [-1, 0]
    velocity: [{time: [0, 0.12, 1], value: [0, -0.005, -0.005]}, 0]
time: {duration: 0.26, courant: 0.5}
output: {field_interval: 0.13, series_interval: 0.002}
