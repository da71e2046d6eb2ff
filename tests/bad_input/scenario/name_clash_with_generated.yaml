# bad input: a condition named 'velocity1', the default name of the second velocity condition
# exit: 2
# message: {file}:14:5: conditions[1]
# message: default
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {name: velocity1, type: velocity, face: y_min, velocity_y: 0}
  - {type: velocity, face: x_min, velocity_x: 0}
