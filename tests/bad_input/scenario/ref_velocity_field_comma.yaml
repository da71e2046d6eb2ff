# bad input: a velocity_field name with a comma
# exit: 2
# message: {file}:9:38: bodies[0].velocity_field: the name 'upper,lower' has a comma, which would break the column names
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, velocity_field: "upper,lower", box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
