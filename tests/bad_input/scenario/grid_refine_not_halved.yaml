# bad input: a refine cell size that is not the grid's halved k times (0.03 of 0.1)
# exit: 2
# message: {file}:9:53: grid.refine[0].cell_size: must be the grid's cell_size (0.100000 m) halved a whole number of
tsuchi: 1
grid:
  origin: [0, 0]
  extent: [1, 1]
  cell_size: 0.1
  refine: [{axis: y, from: 0.4, to: 0.6, cell_size: 0.03}]
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
