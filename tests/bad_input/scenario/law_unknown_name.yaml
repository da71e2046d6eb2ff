# bad input: a law 'mohr_coloumb' (misspelt)
# exit: 2
# message: {file}:8:23: unknown constitutive law 'mohr_coloumb'
# message: did you mean 'mohr_coulomb'?
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: mohr_coloumb, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 30}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
