# bad input: a contact that names one body
# exit: 2
# message: {file}:12:14: contact[0].bodies: expected 2 names, got 1 (the two bodies in contact)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: a, material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.4]}}
  - {name: b, material: soil, box: {min: [0.2, 0.4], max: [0.8, 0.6]}}
contact:
  - {bodies: [a], friction: 0.3}
time: {duration: 0.01}
