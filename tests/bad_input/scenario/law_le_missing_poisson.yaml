# bad input: linear_elastic without poisson_ratio
# exit: 2
# message: {file}:7:5: materials[0]: constitutive law 'linear_elastic' needs parameter 'poisson_ratio': Poisson's ratio
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
