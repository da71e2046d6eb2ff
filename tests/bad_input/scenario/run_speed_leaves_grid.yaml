# bad input: a body at 1e6 m/s: leaves the grid in the first steps (run fails, exit 3)
# command: run
# exit: 3
# message: particle 21 (material 'soil') left the grid
# message: Enlarge the grid, constrain the body, or set grid.leaving_particles: remove
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: linear_elastic, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3}
bodies:
  - {material: soil, velocity: [1.0e6, 0], box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
