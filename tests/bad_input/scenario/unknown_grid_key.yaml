# bad input: 'cellsize' for 'cell_size' in grid
# exit: 2
# message: {file}:6:40: grid: unknown key 'cellsize'
# message: did you mean 'cell_size'?
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cellsize: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
