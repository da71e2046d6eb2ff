# Two elastic disks colliding (Sulsky, Zhou & Schreyer 1995): disks of radius 0.2 centred at
# (0.25, 0.25) and (0.75, 0.75), moving towards each other at (0.1, 0.1) and (-0.1, -0.1).
# No boundary is touched; total energy (kinetic + strain) should be conserved.
tsuchi: 1
title: colliding elastic disks (Sulsky et al. 1995)
dimension: 2
scheme: musl
grid:
  origin: [0, 0]
  extent: [1, 1]
  cell_size: 0.05
shape_function: linear
materials:
  - {name: elastic, law: linear_elastic, density: 1000, youngs_modulus: 1000, poisson_ratio: 0.3}
bodies:
  - name: lower_left
    material: elastic
    particles_per_cell: 2
    circle: {centre: [0.25, 0.25], radius: 0.2}
    velocity: [0.1, 0.1]
  - name: upper_right
    material: elastic
    particles_per_cell: 2
    circle: {centre: [0.75, 0.75], radius: 0.2}
    velocity: [-0.1, -0.1]
time:
  duration: 3.0
  courant: 0.5
output:
  field_interval: 0.25
  series_interval: 0.01
