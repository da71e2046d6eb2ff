# A rigid plate (0.2 x 0.02 m, 200 kg/m) dragged at 0.05 m/s over an elastic block under its
# own weight (gravity ramped over 0.05 s): x and rotation held (driven), y free. Coulomb
# contact with mu = 0.3: once it slides, the friction on the plate is mu times the normal
# force, and the normal force is the plate's weight, 1962 N/m (tests/test_contact_slow.cpp).
tsuchi: 1
title: rigid plate dragged over an elastic block
dimension: 2
grid: {origin: [0, 0], extent: [0.6, 0.2], cell_size: 0.01}
shape_function: linear
materials:
  - {name: soil, law: linear_elastic, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
  - {name: plate, law: linear_elastic, density: 50000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0, 0], max: [0.6, 0.1]}}
  - name: plate
    material: plate
    box: {min: [0.1, 0.1], max: [0.3, 0.12]}
    velocity: [0.05, 0]
    rigid: {hold: [x, rotation]}
contact:
  - {bodies: [plate, block], friction: 0.3}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.05}}
time: {duration: 0.2}
output: {field_interval: 0.1, series_interval: 0.005}
