# bad input: a material name with a comma (names head CSV columns)
# exit: 2
# message: {file}:7:12: materials[0].name: the name 'soil, loose' has a comma, which would break the column names of
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: "soil, loose", law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: "soil, loose", box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
