# bad input: a time step of 1e-300 s, a run that would never end (issue 17, item 5)
# command: run
# exit: 2
# message: about 1e+300 steps
# message: --max-steps
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 1, dt: 1.0e-300}
