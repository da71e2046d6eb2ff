# bad input: density -1800
# exit: 2
# message: {file}:7:48: materials[0].density: value -1800 is out of range; density [kg/m^3] must be in (0, inf) (initial density rho0)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: -1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
