# bad input: a 2-D rigid body given a 3-vector angular velocity
# exit: 2
# message: {file}:11:103: bodies[1].rigid.angular_velocity: expected a finite real number, got a list
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: ground, material: soil, box: {min: [0.0, 0.0], max: [1.0, 0.4]}}
  - {name: plate, material: steel, box: {min: [0.2, 0.4], max: [0.8, 0.5]}, rigid: {angular_velocity: [0, 0, 1]}}
time: {duration: 0.01}
