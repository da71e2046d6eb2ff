# bad input: a polygon vertex with three coordinates in 2-D
# exit: 2
# message: {file}:9:55: bodies[0].polygon.vertices: expected [x, y]
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, polygon: {vertices: [[0.2, 0.2], [0.8, 0.2, 0], [0.5, 0.6]]}}
time: {duration: 0.01}
