# bad input: a geostatic surcharge of -10 kPa (a pull on the surface)
# exit: 2
# message: {file}:9:122: bodies[0].initial_stress.surcharge: value -10000 is out of range; surcharge [Pa] must be in [0, inf) (q, a pressure on the surface)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}, initial_stress: {type: geostatic, surface: 0.6, surcharge: -1.0e4}}
time: {duration: 0.01}
