# bad input: a box given as {from, to} instead of {min, max}
# exit: 2
# message: {file}:10:28: bodies[0].box: unknown key 'from'
# message: Allowed keys: min, max
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {from: [0.2, 0.2], to: [0.8, 0.6]}}
time: {duration: 0.01}
