# bad input: a velocity condition on face 'bottom'
# exit: 2
# message: {file}:13:28: conditions[0].face: 'bottom' is not allowed
# message: expected one of: x_min, x_max, y_min, y_max, z_min, z_max
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: velocity, face: bottom, velocity_y: 0}
