# bad input: traction on surface 'top'
# exit: 2
# message: {file}:13:54: conditions[0].surface: 'top' is not allowed
# message: expected one of: x_min, x_max, y_min, y_max, z_min, z_max
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: traction, traction: [0, -1.0e3], surface: top, box_min: [0.2, 0.55], box_max: [0.8, 0.6]}
