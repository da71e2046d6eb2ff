# bad input: a material no body uses (a typo elsewhere?) is accepted: exit 0
# exit: 0
# message: # {file}: valid. The scenario with every default filled in
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
  - {name: clay, law: linear_elastic, density: 1900, youngs_modulus: 5.0e6, poisson_ratio: 0.4}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
