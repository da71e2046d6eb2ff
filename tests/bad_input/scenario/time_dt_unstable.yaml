# bad input: a fixed dt of 1e-2 s, about 9 times the stable step (h / c = 1.2e-3 s), under gravity: the run must stop cleanly
# command: run
# exit: 3
# message: constitutive law 'linear_elastic' of material 'soil' failed at particle 0 (position (0.435213, 0.430134) m) at step 9, t = 0.09 s
# message: reduce the time step
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.5, dt: 1.0e-2}
conditions:
  - {type: gravity, acceleration: [0, -9.81]}
  - {type: velocity, face: y_min, velocity_y: 0}
