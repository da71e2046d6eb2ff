# bad input: bspline on a graded grid (refine), which it does not support
# exit: 2
# message: {file}:15:17: shape function 'bspline' does not support a graded grid (grid.refine); use `linear` or `gimp`
tsuchi: 1
grid:
  origin: [0, 0]
  extent: [1, 1]
  cell_size: 0.1
  refine: [{axis: y, from: 0.4, to: 0.6, cell_size: 0.05}]
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
shape_function: bspline
