# A rigid steel ball pressed by a force into a Drucker-Prager block on a held floor, under
# gravity, in 3-D (USF, uGIMP), 0.06 s: tests/test_restart.cpp and tests/test_readers.sh.
tsuchi: 1
dimension: 3
scheme: usf
grid: {origin: [0, 0, 0], extent: [0.4, 0.4, 0.4], cell_size: 0.05}
shape_function: gimp
materials:
  - {name: soil, law: drucker_prager, density: 1800, youngs_modulus: 2.0e6, poisson_ratio: 0.3,
     friction_angle: 30, dilatancy_angle: 0, cohesion: 2000}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.05, 0.05, 0.05], max: [0.35, 0.25, 0.35]}}
  - {name: ball, material: steel, sphere: {centre: [0.2, 0.3, 0.2], radius: 0.05},
     rigid: {force: [0, -200, 0]}}
contact:
  - {bodies: [block, ball], friction: 0.3}
conditions:
  - {type: velocity, face: y_min, velocity_x: 0, velocity_y: 0, velocity_z: 0}
  - {type: gravity, acceleration: [0, -9.81, 0]}
time: {duration: 0.06, courant: 0.5}
output: {field_interval: 0.015, series_interval: 0.0005}
