# bad input: a refine band beyond the grid
# exit: 2
# message: {file}:9:28: grid.refine[0].from: the band [from, to] must lie within the grid, from 0.000000 to 1.000000 m
tsuchi: 1
grid:
  origin: [0, 0]
  extent: [1, 1]
  cell_size: 0.1
  refine: [{axis: y, from: 1.2, to: 1.4, cell_size: 0.05}]
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
