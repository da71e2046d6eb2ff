# bad input: a duration of zero
# exit: 2
# message: {file}:10:18: time.duration: value 0 is out of range; duration [s] must be in (0, inf) (end time (not with stages: each has its own))
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0}
