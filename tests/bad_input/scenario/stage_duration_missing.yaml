# bad input: a stage without a duration
# exit: 2
# message: {file}:11:5: stages[0]: missing required key 'duration'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
stages:
  - {name: settle, energy_ratio: 1.0e-4}
