# bad input: mohr_coulomb tension_cutoff -1 kPa
# exit: 2
# message: {file}:8:42: materials[0].tension_cutoff: value -1000 is out of range; tension_cutoff [Pa] must be in [0
tsuchi: 1
grid: {origin: [0, 0], extent: [1, 1], cell_size: 0.1}
materials:
  - {name: soil, law: mohr_coulomb, density: 1800, youngs_modulus: 1.0e7, poisson_ratio: 0.3,
     friction_angle: 30, tension_cutoff: -1.0e3}
bodies:
  - {material: soil, box: {min: [0.2, 0.2], max: [0.8, 0.6]}}
time: {duration: 0.01}
