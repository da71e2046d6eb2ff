# A column of dry sand (Drucker-Prager, phi = 33 deg, c = 0) released on a rough base: it
# slumps and spreads until its slopes are stable. A demonstration of the soil laws in a
# boundary-value problem; tests/test_soil_scenarios.cpp checks it.
tsuchi: 1
title: sand column collapse, Drucker-Prager
dimension: 2
grid:
  origin: [0, 0]
  extent: [0.8, 0.3]
  cell_size: 0.01
shape_function: {type: gimp, variant: cpGIMP}
materials:
  - name: sand
    law: drucker_prager
    density: 1600
    youngs_modulus: 5.0e6
    poisson_ratio: 0.3
    friction_angle: 33
    dilatancy_angle: 0
    cohesion: 0
    cone: plane_strain
bodies:
  - {name: column, material: sand, particles_per_cell: 2, box: {min: [0, 0], max: [0.1, 0.2]}}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: symmetry, type: velocity, face: x_min, velocity_x: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
time: {duration: 0.5, courant: 0.5}
output: {field_interval: 0.05, series_interval: 0.005}
