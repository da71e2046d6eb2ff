# A free rigid disk (radius 0.1 m) rolling down an elastic incline (theta = 30 deg, the
# surface along the grid, gravity tilted), Coulomb contact mu = 0.5 >= tan(theta) / 3: it
# rolls without slipping at (2/3) g sin(theta) = 3.27 m/s^2 (a solid disk, I = M R^2 / 2).
# tests/test_contact_slow.cpp runs it at h = 5 mm (20 cells across the radius).
tsuchi: 1
title: rigid disk rolling down an MPM incline
dimension: 2
grid: {origin: [0, 0], extent: [0.6, 0.35], cell_size: 0.01}
shape_function: linear
materials:
  - {name: elastic, law: linear_elastic, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
  - {name: disk, law: linear_elastic, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
bodies:
  - {name: incline, material: elastic, box: {min: [0, 0], max: [0.6, 0.1]}}
  - {name: disk, material: disk, circle: {centre: [0.15, 0.2], radius: 0.1}, rigid: {}}
contact:
  - {bodies: [disk, incline], friction: 0.5}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: gravity, type: gravity, acceleration: [4.905, -8.4957]}
time: {duration: 0.3}
output: {field_interval: 0.05, series_interval: 0.002}
