# bad input: drucker_prager with cohesion -5 kPa
# exit: 2
# message: {file}:8:36: materials[0].cohesion: value -5000 is out of range; cohesion [Pa] must be in [0, inf) ((peak)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: drucker_prager, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 30, cohesion: -5.0e3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
