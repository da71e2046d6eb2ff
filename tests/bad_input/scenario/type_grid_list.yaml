# bad input: grid given as a list of its values
# exit: 2
# message: {file}:5:7: grid: expected a mapping (key: value lines), got a list
tsuchi: 1
grid: [[0, 0], [1, 1], 0.1]
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
