# bad input: two bodies named 'block'
# exit: 2
# message: {file}:11:12: bodies[1].name
# message: used twice
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: block, material: soil, box: {min: [0.1, 0.1], max: [0.4, 0.4]}}
  - {name: block, material: soil, box: {min: [0.6, 0.6], max: [0.9, 0.9]}}
time: {duration: 0.01}
