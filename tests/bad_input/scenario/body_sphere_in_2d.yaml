# bad input: a sphere in a 2-D scenario
# exit: 2
# message: {file}:9:30: bodies[0].sphere: exists in 3-D only; this is a 2-D scenario
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, sphere: {centre: [0.5, 0.5], radius: 0.2}}
time: {duration: 0.01}
