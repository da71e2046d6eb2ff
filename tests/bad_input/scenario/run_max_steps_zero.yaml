# bad input: --max-steps 0 given on the command line
# command: run --max-steps 0
# exit: 2
# message: --max-steps takes a whole number from 1 to 1e15, not '0'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
