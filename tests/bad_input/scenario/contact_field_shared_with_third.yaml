# bad input: a body in a contact shares its field with a third body
# exit: 2
# message: {file}:14:14: contact 'contact_a_b': body 'a' shares velocity field 'left' with body 'c'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: a, material: soil, velocity_field: left, box: {min: [0.0, 0.0], max: [0.4, 0.4]}}
  - {name: c, material: soil, velocity_field: left, box: {min: [0.0, 0.4], max: [0.4, 0.8]}}
  - {name: b, material: soil, box: {min: [0.4, 0.0], max: [0.8, 0.4]}}
contact:
  - {bodies: [a, b], friction: 0.3}
time: {duration: 0.01}
