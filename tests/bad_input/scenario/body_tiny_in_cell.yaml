# bad input: a box too small to hold a particle centre (between sub-cell centres)
# exit: 2
# message: {file}:9:5: body 'body0' has no particles: its region lies outside the grid or is smaller than a particle
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.51, 0.51], max: [0.52, 0.52]}}
time: {duration: 0.01}
