# bad input: a velocity condition with both a face and a box
# exit: 2
# message: {file}:12:5: select the nodes with either face (x_min, x_max, y_min, ...) or box_min and box_max, not both
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: velocity, face: y_min, box_min: [0, 0], box_max: [1, 0.1], velocity_y: 0}
