# bad input: linear_elastic given bulk and shear moduli (only drucker_prager/mohr_coulomb take them)
# exit: 2
# message: {file}:7:68: materials[0]: constitutive law 'linear_elastic' has no parameter 'bulk_modulus'
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, bulk_modulus: 8.3e6, shear_modulus: 3.8e6}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
