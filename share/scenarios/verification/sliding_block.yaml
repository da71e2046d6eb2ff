# An elastic block sliding on a rigid floor with Coulomb friction (mu = 0.3) under gravity,
# launched at v0 = 1 m/s: it decelerates at mu g and stops after v0^2 / (2 mu g) = 0.170 m.
# tests/test_rigid_wall.cpp also runs it frictionless (no deceleration).
tsuchi: 1
title: block sliding on a frictional floor
dimension: 2
grid:
  origin: [0, 0]
  extent: [0.6, 0.24]
  cell_size: 0.02
shape_function: linear
materials:
  - {name: block, law: linear_elastic, density: 2000, youngs_modulus: 5.0e7, poisson_ratio: 0.25}
bodies:
  - name: block
    material: block
    particles_per_cell: 2
    box: {min: [0.04, 0.04], max: [0.20, 0.12]}
    velocity: [1.0, 0.0]
conditions:
  - name: floor
    type: rigid_wall
    corner: [0, 0.04]
    edge: [0.6, 0]
    normal: [0, 1]
    contact: coulomb
    friction_coefficient: 0.3
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
time: {duration: 0.5, courant: 0.5}
output: {field_interval: 0.1, series_interval: 0.005}
