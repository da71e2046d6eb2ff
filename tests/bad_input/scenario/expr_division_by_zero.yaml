# bad input: a body velocity 1 / (x - x): 1/0 at every particle
# exit: 2
# message: {file}:9:5: body 'body0': the initial velocity is not finite at (0.225000, 0.225000)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, velocity: ["1 / (x - x)", 0], box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
