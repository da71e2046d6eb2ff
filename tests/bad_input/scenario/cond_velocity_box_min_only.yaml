# bad input: a velocity condition with box_min but no box_max
# exit: 2
# message: {file}:12:5: a box needs both box_min and box_max
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: velocity, box_min: [0, 0], velocity_y: 0}
