# bad input: the grid origin as a mapping {x: 0, y: 0} instead of a list
# exit: 2
# message: {file}:5:16: grid.origin: expected a list of numbers such as [0, 1], got a mapping
tsuchi: 1
grid: {origin: {x: 0, y: 0}, extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
