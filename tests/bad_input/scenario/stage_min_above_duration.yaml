# bad input: a stage min_duration longer than its duration
# exit: 2
# message: {file}:11:50: stages[0].min_duration: must lie between 0 and the stage's duration [s]
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
stages:
  - {name: settle, duration: 0.01, min_duration: 0.02}
