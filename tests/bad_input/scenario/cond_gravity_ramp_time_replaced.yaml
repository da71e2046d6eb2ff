# bad input: gravity's ramp_time of earlier versions: the message says what replaced it
# exit: 2
# message: {file}:12:58: conditions[0].ramp_time: was replaced by amplitude: {half_cosine_ramp: T} (docs/scenario-reference.md, "Time functions")
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
conditions:
  - {type: gravity, acceleration: [0, -9.81], ramp_time: 0.1}
