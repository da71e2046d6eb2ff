# bad input: gimp (3 nodes per direction) on a grid one cell wide
# exit: 2
# message: {file}:11:17: shape function 'gimp' needs at least 2 cells in each direction; the grid has 1 in y: refine
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 0.1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.0], max: [0.8, 0.1]}}
time: {duration: 0.01}
shape_function: gimp
