# bad input: a stage energy_ratio of -1e-4
# exit: 2
# message: {file}:11:50: stages[0].energy_ratio: value -0.0001 is out of range; energy_ratio must be in [0, inf) (> 0: the stage ends once the kinetic energy is below this fraction of the strain energy; 0: it runs its whole duration)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
stages:
  - {name: settle, duration: 0.01, energy_ratio: -1.0e-4}
