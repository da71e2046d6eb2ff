# bad input: mohr_coulomb given drucker_prager's 'cone' parameter
# exit: 2
# message: {file}:9:32: materials[0]: constitutive law 'mohr_coulomb' has no parameter 'cone'
# message: Its parameters: youngs_modulus, poisson_ratio, bulk_modulus, shear_modulus, friction_angle
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: mohr_coulomb, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 30, cone: compression}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
