# bad input: mohr_coulomb friction_angle -5
# exit: 2
# message: {file}:8:22: materials[0].friction_angle: value -5 is out of range; friction_angle [deg] must be in [0, 90)
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: mohr_coulomb, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: -5}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
