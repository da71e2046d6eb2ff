# bad input: a duration of 1e300 s with the courant step: a run that would never end
# command: run
# exit: 2
# message: the run would take about
# message: over 1e+300 s), more than the limit of 100000000
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 1.0e300}
