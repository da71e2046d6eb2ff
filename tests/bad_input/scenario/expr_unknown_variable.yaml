# bad input: a body velocity depending on time 't' (expressions are of position only)
# exit: 2
# message: {file}:9:33: bodies[0].velocity: character 7 of expression '0.1 * t': unknown name 't' (known: x, y, z, pi, sin
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, velocity: ["0.1 * t", 0], box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
