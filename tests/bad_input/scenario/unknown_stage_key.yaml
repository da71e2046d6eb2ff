# bad input: 'energy_ration' in a stage
# exit: 2
# message: {file}:13:36: stages[0]: unknown key 'energy_ration'
# message: did you mean 'energy_ratio'?
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {courant: 0.5}
stages:
  - {name: settle, duration: 0.01, energy_ration: 1.0e-4}
