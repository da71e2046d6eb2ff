# A rigid strip footing pushed into weightless Tresca soil (half model, the symmetry plane at
# x = 0): footing half-width b = 0.5 m, ten cells across it, undrained strength c_u = 10 kPa.
# Prandtl: the bearing pressure tends to q_u = (2 + pi) c_u = 51.4 kPa. Plastic flow at
# phi = psi = 0 is isochoric, so the nodally averaged volumetric strain (theory.md) keeps the
# grid from locking. tests/test_footing.cpp runs it with every shape function.
tsuchi: 1
title: strip footing on weightless Tresca soil
dimension: 2
volumetric_strain: nodal_average
grid: {origin: [0, 0], extent: [2.5, 1.7], cell_size: 0.05}
shape_function: linear
materials:
  - {name: clay, law: mohr_coulomb, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 0, dilatancy_angle: 0, cohesion: 10000}
bodies:
  - {name: soil, material: clay, particles_per_cell: 2, box: {min: [0, 0], max: [2.5, 1.5]}}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: axis, type: velocity, face: x_min, velocity_x: 0}
  - {name: side, type: velocity, face: x_max, velocity_x: 0}
  - {name: footing, type: rigid_wall, corner: [0, 1.5], edge: [0.5, 0], normal: [0, -1],
     velocity: [0, {time: [0, 0.05], value: [0, -0.1]}]}
time: {duration: 1.025, courant: 0.5}   # to a settlement of 0.1 B
output: {field_interval: 0.1, series_interval: 0.005}
