# bad input: drucker_prager cone 'compresion'
# exit: 2
# message: {file}:9:32: materials[0].cone: 'compresion' is not allowed; expected one of: compression, extension
# message: (did you mean 'compression'?)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: drucker_prager, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 30, cone: compresion}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
