# bad input: a negative friction coefficient
# exit: 2
# message: {file}:12:32: contact[0].friction: value -0.3 is out of range; friction must be in [0, inf) (Coulomb's coefficient mu between them; 0 = frictionless)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: a, material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.4]}}
  - {name: b, material: soil, box: {min: [0.2, 0.4], max: [0.8, 0.6]}}
contact:
  - {bodies: [a, b], friction: -0.3}
time: {duration: 0.01}
