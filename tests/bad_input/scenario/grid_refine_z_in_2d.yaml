# bad input: a refine band across z in 2-D
# exit: 2
# message: {file}:9:19: grid.refine[0].axis: a 2-D grid has no axis z; give x or y
tsuchi: 1
grid:
  origin: [0, 0]
  extent: [1, 1]
  cell_size: 0.1
  refine: [{axis: z, from: 0.4, to: 0.6, cell_size: 0.05}]
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
