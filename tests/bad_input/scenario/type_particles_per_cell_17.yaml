# bad input: particles_per_cell 17 (above the limit of 16)
# exit: 2
# message: {file}:9:42: bodies[0].particles_per_cell: value 17 is out of range; particles_per_cell must be in [1, 16] (n: particles per cell in each direction)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, particles_per_cell: 17, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
