# An elastic block sliding down an elastic incline (theta = 30 deg, mu = 0.3), both MPM bodies
# in Coulomb contact (docs/theory.md, "Contact between bodies"). The incline's surface lies
# along the grid; gravity is tilted instead: g = 9.81 (sin 30, -cos 30). The block
# accelerates at g (sin theta - mu cos theta) = 2.356 m/s^2 down the slope (+x).
# tests/test_contact_slow.cpp runs it, and with mu = 0.7 > tan theta (it sticks).
tsuchi: 1
title: block on an incline, MPM against MPM
dimension: 2
grid:
  origin: [0, 0]
  extent: [0.6, 0.25]
  cell_size: 0.01
shape_function: linear
materials:
  - {name: elastic, law: linear_elastic, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
bodies:
  - {name: incline, material: elastic, box: {min: [0, 0], max: [0.6, 0.1]}}
  - {name: block, material: elastic, box: {min: [0.05, 0.1], max: [0.25, 0.2]}}
contact:
  - {bodies: [block, incline], friction: 0.3}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: gravity, type: gravity, acceleration: [4.905, -8.4957]}
time: {duration: 0.3, courant: 0.5}
output: {field_interval: 0.05, series_interval: 0.005}
