# strip_footing.yaml with the footing a rigid body (docs/theory.md, "Rigid bodies") in place of
# the rigid wall: a box 0.5 x 0.1 m driven down at 0.1 m/s from the start (x, y and rotation
# held), in smooth contact with the soil (friction 0). Weightless Tresca soil, c_u = 10 kPa,
# half model; Prandtl q_u = (2 + pi) c_u = 51.4 kPa. tests/test_contact_slow.cpp runs it at 5
# and 10 cells across the half-width: the pressure averaged over windows of 0.02 B of
# settlement moves by less than 2 % of q_u from one window to the next over s/B = 0.02-0.10.
tsuchi: 1
title: rigid-body strip footing on weightless Tresca soil
dimension: 2
volumetric_strain: nodal_average
grid: {origin: [0, 0], extent: [2.5, 1.7], cell_size: 0.05}
shape_function: linear
materials:
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: clay, law: mohr_coulomb, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 0, dilatancy_angle: 0, cohesion: 10000}
bodies:
  - {name: soil, material: clay, particles_per_cell: 2, box: {min: [0, 0], max: [2.5, 1.5]}}
  - name: footing
    material: steel
    box: {min: [0, 1.5], max: [0.5, 1.6]}
    velocity: [0, -0.1]
    rigid: {hold: [x, y, rotation]}
contact:
  - {bodies: [footing, soil], friction: 0}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: axis, type: velocity, face: x_min, velocity_x: 0}
  - {name: side, type: velocity, face: x_max, velocity_x: 0}

time: {duration: 1.025, courant: 0.5}   # to a settlement of 0.1 B
output: {field_interval: 0.1, series_interval: 0.005}
