# bad input: a velocity condition on face z_min in a 2-D scenario
# exit: 2
# message: {file}:12:28: parameter 'face' 'z_min' does not exist in 2-D
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: velocity, face: z_min, velocity_x: 0}
