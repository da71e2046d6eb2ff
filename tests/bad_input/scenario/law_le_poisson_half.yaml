# bad input: linear_elastic with poisson_ratio 0.5 (incompressible: the bulk modulus is infinite)
# exit: 2
# message: {file}:7:92: materials[0].poisson_ratio: value 0.5 is out of range; poisson_ratio must be in [-0.999, 0.5)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.5}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
