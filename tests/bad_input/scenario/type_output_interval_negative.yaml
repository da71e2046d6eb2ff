# bad input: a negative field_interval
# exit: 2
# message: {file}:11:26: output.field_interval: value -0.001 is out of range; field_interval [s] must be in [0, inf) (HDF5 fields every this much simulated time, and at the start and the end; 0 = start and end only; default duration / 10)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
output: {field_interval: -0.001}
