# bad input: a geostatic k0 of -0.5
# exit: 2
# message: {file}:9:115: bodies[0].initial_stress.k0: value -0.5 is out of range; k0 must be in [0, inf) (horizontal over vertical stress; default: the body's law's K0 (1 - sin phi for drucker_prager and mohr_coulomb, nu / (1 - nu) for linear_elastic))
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}, initial_stress: {type: geostatic, surface: 0.6, k0: -0.5}}
time: {duration: 0.01}
