# bad input: a geostatic gravity of -9.81 (the sign of an acceleration vector)
# exit: 2
# message: {file}:9:120: bodies[0].initial_stress.gravity: value -9.81 is out of range; gravity [m/s^2] must be in [0, inf) (g, acting along -y)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}, initial_stress: {type: geostatic, surface: 0.6, gravity: -9.81}}
time: {duration: 0.01}
