# bad input: a cell size of zero
# exit: 2
# message: {file}:5:51: grid.cell_size: value 0 is out of range; cell_size [m] must be in (0, inf) (h: square (cubic) cells; the coarse cell size where refine grades the grid)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
