# bad input: '2 x' for '2 * x' in a body velocity
# exit: 2
# message: {file}:9:33: bodies[0].velocity: character 3 of expression '2 x': unexpected 'x'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, velocity: ["2 x", 0], box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
