# The block on the incline of block_on_incline.yaml, with the incline's surface cut across
# the grid at 30 deg and gravity vertical: both bodies are polygons, their particles on the
# grid's lattice, so the surface is a staircase at the particles' scale. The block
# (0.2 x 0.1 m) starts on the surface; it accelerates at g (sin 30 - mu cos 30) = 2.356
# m/s^2 down the slope. tests/test_contact_slow.cpp runs it at h = 5 mm.
tsuchi: 1
title: block on an incline cut across the grid
dimension: 2
grid: {origin: [0, 0], extent: [0.7, 0.6], cell_size: 0.01}
shape_function: linear
materials:
  - {name: elastic, law: linear_elastic, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
bodies:
  - name: incline
    material: elastic
    polygon: {vertices: [[0, 0], [0.6, 0], [0.6, 0.103590], [0, 0.45]]}
  - name: block
    material: elastic
    polygon:
      vertices: [[0.08, 0.403812], [0.253205, 0.303812], [0.303205, 0.390415], [0.13, 0.490415]]
contact:
  - {bodies: [block, incline], friction: 0.3}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
time: {duration: 0.3}
output: {field_interval: 0.01, series_interval: 0.005}
