# A body thrown out of the grid (linear_elastic, a traction on it; removed as it leaves) and
# one that stays (Drucker-Prager, with state variables), 0.1 s: tests/test_conditions.cpp
# (removal), tests/test_restart.cpp and, refined, tests/test_restart_kill.sh.
tsuchi: 1
dimension: 2
grid: {origin: [0, 0], extent: [0.4, 0.2], cell_size: 0.02, leaving_particles: remove}
shape_function: linear
materials:
  - {name: a, law: linear_elastic, density: 1000, youngs_modulus: 1.0e5, poisson_ratio: 0.3}
  - {name: b, law: drucker_prager, density: 1000, youngs_modulus: 1.0e5, poisson_ratio: 0.3,
     friction_angle: 30, dilatancy_angle: 0, cohesion: 1000}
bodies:
  - {name: mover, material: a, particles_per_cell: 2, box: {min: [0.3, 0.06], max: [0.36, 0.12]},
     velocity: [1.0, 0]}
  - {name: stayer, material: b, particles_per_cell: 3, box: {min: [0.04, 0.06], max: [0.1, 0.12]}}
conditions:
  - {name: push, type: traction, traction: [1.0, 0], surface: x_max,
     box_min: [0.35, 0.06], box_max: [0.36, 0.12]}
time: {duration: 0.1, courant: 0.5}
