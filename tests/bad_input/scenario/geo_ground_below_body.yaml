# bad input: a geostatic surface at y = 0.1 m, below the whole body (0.2 to 0.6 m): every particle would start unstressed
# exit: 2
# message: {file}:10:
# message: surface
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}, initial_stress: {type: geostatic, surface: 0.1}}
time: {duration: 0.01}
