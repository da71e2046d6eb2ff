# A rigid plate (0.2 x 0.01 m, 8000 kg/m3) pressed by 1000 N/m at its centroid (ramped over
# 0.05 s) onto a Drucker-Prager sand layer under its own weight (phi = 33 deg, psi = 0, c = 0,
# plane-strain cone, geostatic start), then dragged from 0.1 s at up to 0.05 m/s: rotation held
# and x driven by a velocity table, y free. Coulomb contact with mu = 0.3, below the sand's
# Davis ratio sin(phi) = 0.545: the plate slides on the sand, and friction / normal is mu
# (tests/test_contact_slow.cpp). With mu above the Davis ratio the sand fails instead; what
# that gives is in docs/validation.md.
tsuchi: 1
title: rigid plate dragged over a Drucker-Prager sand layer
dimension: 2
grid: {origin: [0, 0], extent: [0.6, 0.07], cell_size: 0.005}
shape_function: linear
materials:
  - {name: sand, law: drucker_prager, density: 2000, youngs_modulus: 2.0e7, poisson_ratio: 0.3,
     friction_angle: 33, dilatancy_angle: 0, cohesion: 0, cone: plane_strain}
  - {name: steel, law: linear_elastic, density: 8000, youngs_modulus: 2.0e7, poisson_ratio: 0.3}
bodies:
  - {name: layer, material: sand, box: {min: [0, 0], max: [0.6, 0.05]},
     initial_stress: {type: geostatic, surface: 0.05}}
  - name: plate
    material: steel
    box: {min: [0.15, 0.05], max: [0.35, 0.06]}
    rigid: {hold: [rotation], force: [0, -1000], amplitude: {half_cosine_ramp: 0.05},
            drive: {velocity_x: {time: [0, 0.1, 0.15], value: [0, 0, 0.05]}}}
contact:
  - {bodies: [plate, layer], friction: 0.3}
conditions:
  - {name: base, type: velocity, face: y_min, velocity_x: 0, velocity_y: 0}
  - {name: left, type: velocity, face: x_min, velocity_x: 0}
  - {name: right, type: velocity, face: x_max, velocity_x: 0}
  - {name: gravity, type: gravity, acceleration: [0, -9.81]}
time: {duration: 0.5}
output: {field_interval: 0.1, series_interval: 0.002}
