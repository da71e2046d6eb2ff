# bad input: a gravity ramp of -1 s
# exit: 2
# message: {file}:12:77: conditions[0].amplitude.half_cosine_ramp: the ramp's duration must be 0 (at once) or positive [s]
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: gravity, acceleration: [0, -9.81], amplitude: {half_cosine_ramp: -1}}
