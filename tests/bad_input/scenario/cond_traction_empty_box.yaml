# bad input: a traction box that holds no particle (above the body)
# exit: 2
# message: {file}:12:5: conditions[0]: the traction condition's box holds no particle: put it around the particles of
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: traction, traction: [0, -1.0e3], surface: y_max, box_min: [0.2, 0.8], box_max: [0.8, 0.9]}
