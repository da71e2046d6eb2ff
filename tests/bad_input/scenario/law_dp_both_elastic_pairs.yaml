# bad input: drucker_prager given both E/nu and K/G (which one counts?)
# exit: 2
# message: {file}:8:5:
# message: not both
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: drucker_prager, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     bulk_modulus: 8.3e6, shear_modulus: 3.8e6, friction_angle: 30}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
