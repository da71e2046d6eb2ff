# bad input: normal_from names a body outside the pair
# exit: 2
# message: {file}:12:50: contact[0].normal_from: must be one of the pair's bodies, 'a' or 'b'; got 'c'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: a, material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.4]}}
  - {name: b, material: soil, box: {min: [0.2, 0.4], max: [0.8, 0.6]}}
contact:
  - {bodies: [a, b], friction: 0.3, normal_from: c}
time: {duration: 0.01}
