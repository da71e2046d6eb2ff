# bad input: mohr_coulomb given shear_modulus alone
# exit: 2
# message: {file}:7:5: mohr_coulomb: give youngs_modulus and poisson_ratio, or bulk_modulus and shear_modulus
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: mohr_coulomb, density: 1800, shear_modulus: 3.8e6, friction_angle: 30}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
