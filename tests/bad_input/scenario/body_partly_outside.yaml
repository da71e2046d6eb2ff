# bad input: a body reaching beyond the grid's right edge
# exit: 2
# message: {file}:9:5: body 'body0' reaches beyond the grid in x (it spans 0.500000 to 1.300000 m, the grid 0.000000 to
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.5, 0.2], max: [1.3, 0.6]}}
time: {duration: 0.01}
