# bad input: linear_elastic youngs_modulus "10 MPa"
# exit: 2
# message: {file}:7:70: materials[0].youngs_modulus: expected a finite real number, got '10 MPa'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 10 MPa, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
