# bad input: both a fixed dt and a courant number
# exit: 2
# message: {file}:10:45: time.courant: give either dt or courant, not both (the time step: a fixed dt, or courant for an automatic one)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01, dt: 1.0e-5, courant: 0.5}
