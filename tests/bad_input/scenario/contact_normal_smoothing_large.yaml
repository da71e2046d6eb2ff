# bad input: a normal smoothing of 50 cells
# exit: 2
# message: {file}:12:55: contact[0].normal_smoothing: value 50 is out of range; normal_smoothing must be in [0, 5] (nodes each way over which that body's mass gradient is summed for the normal)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {name: a, material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.4]}}
  - {name: b, material: soil, box: {min: [0.2, 0.4], max: [0.8, 0.6]}}
contact:
  - {bodies: [a, b], friction: 0.3, normal_smoothing: 50}
time: {duration: 0.01}
