# bad input: contact between two rigid bodies
# exit: 2
# message: {file}:14:14: contact 'contact_a_b': bodies 'a' and 'b' are both rigid
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: ground, material: soil, box: {min: [0.0, 0.0], max: [1.0, 0.2]}}
  - {name: a, material: steel, box: {min: [0.2, 0.2], max: [0.4, 0.4]}, rigid: {}}
  - {name: b, material: steel, box: {min: [0.4, 0.2], max: [0.6, 0.4]}, rigid: {}}
contact:
  - {bodies: [a, b], friction: 0.3}
time: {duration: 0.01}
