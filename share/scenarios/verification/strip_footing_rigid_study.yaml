# Issue 18's footing study: a rigid strip footing (B = 1 m, half model, smooth: friction 0)
# pushed 0.1 B into weightless Tresca soil (c_u = 10 kPa, E / c_u = 300, nu = 0.3) in a domain
# of 2.5 B x 3 B; uGIMP with the nodal average against volumetric locking; 32 cells across B
# (h = B / 32). The footing is held in x and rotation and driven down by a velocity table,
# ramped over 0.5 s to 0.01 m/s. Prandtl: q_u = (2 + pi) c_u = 51.4 kPa, smooth or rough.
# docs/validation.md ("Strip footing") gives the three grids (8, 16, 32 cells across B);
# tests/test_contact_slow.cpp runs 8 and 16. Friction 10 makes it rough. About 8 min on 2 cores.
tsuchi: 1
title: rigid strip footing on weightless Tresca soil, 32 cells across B
dimension: 2
volumetric_strain: nodal_average
grid: {origin: [0, 0], extent: [2.5, 3.0625], cell_size: 0.03125}
shape_function: {type: gimp, variant: uGIMP}
materials:
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 3.0e6, poisson_ratio: 0.3}
  - {name: clay, law: mohr_coulomb, density: 1800, youngs_modulus: 3.0e6, poisson_ratio: 0.3,
     friction_angle: 0, dilatancy_angle: 0, cohesion: 10000}
bodies:
  - {name: soil, material: clay, particles_per_cell: 2, box: {min: [0, 0], max: [2.5, 3.0]}}
  - name: footing
    material: steel
    box: {min: [0, 3.0], max: [0.5, 3.0625]}   # two cells thick
    rigid: {hold: [x, rotation], drive: {velocity_y: {time: [0, 0.5], value: [0, -0.01]}}}
contact:
  - {bodies: [footing, soil], friction: 0}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: axis, type: velocity, face: x_min, velocity_x: 0}
  - {name: side, type: velocity, face: x_max, velocity_x: 0}
time: {duration: 10.25, courant: 0.5}   # to a settlement of 0.1 B
output: {field_interval: 1.0, series_interval: 0.025}
