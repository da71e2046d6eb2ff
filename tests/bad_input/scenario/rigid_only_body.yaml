# bad input: a rigid body with nothing to act on
# exit: 2
# message: {file}:9:84: body 'plate' is rigid and the model's only body
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: plate, material: steel, box: {min: [0.2, 0.4], max: [0.8, 0.5]}, rigid: {}}
time: {duration: 0.01}
