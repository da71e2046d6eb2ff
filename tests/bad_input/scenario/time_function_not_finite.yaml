# bad input: a velocity expression that is -inf at t = 0
# exit: 2
# message: {file}:12:34: bodies[1].rigid.drive.velocity_y: the expression is -inf at t = 0; it must be finite there (a value that is not finite later stops the run at that step)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: ground, material: soil, box: {min: [0.0, 0.0], max: [1.0, 0.2]}}
  - {name: plate, material: steel, box: {min: [0.2, 0.2], max: [0.4, 0.3]},
     rigid: {drive: {velocity_y: "log(t)"}}}
time: {duration: 0.01}
