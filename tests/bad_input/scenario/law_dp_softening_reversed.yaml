# bad input: drucker_prager softening_end before softening_start
# exit: 2
# message: {file}:8:92: parameter 'softening_end' must exceed softening_start when residual values are given
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: drucker_prager, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 30, residual_friction_angle: 25, softening_start: 0.1, softening_end: 0.05}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
