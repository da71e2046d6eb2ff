# bad input: a body velocity using 'sinh', which expressions do not offer
# exit: 2
# message: {file}:10:33: bodies[0].velocity: character 1 of expression 'sinh(x)': unknown name 'sinh' (known: x, y, z, pi
# message: (known: x, y, z, pi, sin, cos, tan, exp, log, sqrt, abs)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, velocity: ["sinh(x)", 0], box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
