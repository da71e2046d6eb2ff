# bad input: drucker_prager dilatancy_angle 40 above friction_angle 30
# exit: 2
# message: {file}:8:43: parameter 'dilatancy_angle' must not exceed friction_angle
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: drucker_prager, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 30, dilatancy_angle: 40}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
