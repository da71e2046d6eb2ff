# bad input: 'youngs_modulous' in a linear_elastic material
# exit: 2
# message: {file}:8:71: materials[0]: constitutive law 'linear_elastic' has no parameter 'youngs_modulous'
# message: did you mean 'youngs_modulus'?
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulous: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
