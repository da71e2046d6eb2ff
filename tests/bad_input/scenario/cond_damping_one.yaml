# bad input: local_damping coefficient 1 (the range is [0, 1))
# exit: 2
# message: {file}:12:40: conditions[0].coefficient: value 1 is out of range; coefficient must be in [0, 1) (alpha in
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: local_damping, coefficient: 1}
