# bad input: a rigid body whose velocity varies with position
# exit: 2
# message: {file}:11:87: bodies[1].velocity: a rigid body's velocity is one vector
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: steel, law: linear_elastic, density: 7800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: ground, material: soil, box: {min: [0.0, 0.0], max: [1.0, 0.4]}}
  - {name: plate, material: steel, box: {min: [0.2, 0.4], max: [0.8, 0.5]}, velocity: ["0.1 * y", 0], rigid: {}}
time: {duration: 0.01}
