# bad input: two bodies in contact on one velocity field
# exit: 2
# message: {file}:12:14: contact 'contact_a_b': bodies 'a' and 'b' share velocity field 'shared'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: a, material: soil, velocity_field: shared, box: {min: [0.2, 0.2], max: [0.8, 0.4]}}
  - {name: b, material: soil, velocity_field: shared, box: {min: [0.2, 0.4], max: [0.8, 0.6]}}
contact:
  - {bodies: [a, b], friction: 0.3}
time: {duration: 0.01}
