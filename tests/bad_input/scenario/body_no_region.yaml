# bad input: a body with no region (box, circle or polygon)
# exit: 2
# message: {file}:9:5: bodies[0]: give one of box, circle or polygon (the region to fill)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil}
time: {duration: 0.01}
