# bad input: drucker_prager poisson_ratio -1 (the open end of its range)
# exit: 2
# message: {file}:7:92: materials[0].poisson_ratio: value -1 is out of range; poisson_ratio must be in (-1, 0.5)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: drucker_prager, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: -1,
     friction_angle: 30}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
