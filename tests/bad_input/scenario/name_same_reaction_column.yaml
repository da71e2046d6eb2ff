# bad input: conditions 'left-wall' and 'left_wall', whose reactions.csv columns would both be
# left_wall_force_x (every character but a letter, digit or '_' is written as '_')
# exit: 2
# message: {file}:14:5: condition 'left_wall' (constraint) and condition 'left-wall' both give the reactions.csv column 'left_wall_force_x'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {name: left-wall, type: velocity, face: x_min, velocity_x: 0}
  - {name: left_wall, type: velocity, face: y_min, velocity_y: 0}
