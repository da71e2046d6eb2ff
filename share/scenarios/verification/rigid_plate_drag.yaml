# A rigid plate (0.2 x 0.02 m, 200 kg/m) on an elastic block under its own weight (gravity
# ramped over 0.15 s, 23 of the block's first shear periods), then dragged: its x velocity
# ramps from 0 at 0.15 s to 0.05 m/s at 0.3 s (the issue's rule for loads: ramped over at
# least 20 periods); rotation held, y free. Coulomb contact with mu = 0.3: while it slides,
# the friction on the plate is mu times the normal force, and the normal force the plate's
# weight, 1962 N/m, and the plate keeps its height (tests/test_contact_slow.cpp, over
# 0.35-0.6 s). PIC: under FLIP, XPIC(5) or a 1 % PIC blend the one-sided contact after the
# MUSL re-map rectifies the particles' noise and the plate climbs 0.24-0.71 mm over that
# window; without the re-map the undamped block rings and its surface sticks to the plate
# in part of each cycle (docs/validation.md, "Rigid bodies").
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
    rigid: {hold: [rotation], drive: {velocity_x: {time: [0, 0.15, 0.3], value: [0, 0, 0.05]}}}
contact:
  - {bodies: [plate, block], friction: 0.3}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: 0.15}}
velocity_transfer: {scheme: pic}
time: {duration: 0.6}
output: {field_interval: 0.1, series_interval: 0.005}
