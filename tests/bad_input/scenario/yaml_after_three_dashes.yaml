# bad input: a second YAML document after "---" (silently ignored: the user thinks duration is 5)
# exit: 2
# message: {file}:12:1: a second YAML document begins here
# message: document
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
---
tsuchi: 1
time: {duration: 5}
