# bad input: two velocity conditions prescribing velocity_x of the same nodes to 0 and 0.1
# exit: 2
# message: {file}:14:5: the conditions 'left_fixed' and 'left_pushed' prescribe velocity_x
# message: differently (0 and 0.1 m/s)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {name: left_fixed, type: velocity, face: x_min, velocity_x: 0}
  - {name: left_pushed, type: velocity, box_min: [0, 0], box_max: [0, 1], velocity_x: 0.1}
